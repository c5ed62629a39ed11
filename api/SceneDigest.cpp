#include "SceneDigest.h"

#include "HelperThreads.h"

#include <openssl/evp.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace phongd {

namespace {

class Sha256 {
public:
    Sha256() : m_context(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
        if (!m_context || EVP_DigestInit_ex(m_context.get(), sha256Algorithm(), nullptr) != 1) {
            throw std::runtime_error("SHA-256 is not available");
        }
    }
    void add(const void* data, std::size_t size) { EVP_DigestUpdate(m_context.get(), data, size); }
    void add(std::string_view text) {
        // Each part carries its length, so that no two sequences of parts run together alike.
        const std::uint64_t size = text.size();
        add(&size, sizeof size);
        add(text.data(), text.size());
    }
    Sha256Bytes bytes() {
        Sha256Bytes digest{};
        unsigned int length = 0;
        EVP_DigestFinal_ex(m_context.get(), digest.data(), &length);
        return digest;
    }
    std::string hex() {
        const Sha256Bytes digest = bytes();
        static const char* digits = "0123456789abcdef";
        std::string text;
        for (std::size_t i = 0; i < digest.size(); ++i) {
            text += digits[digest[i] >> 4];
            text += digits[digest[i] & 15];
        }
        return text;
    }

private:
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> m_context;
};

}  // namespace

std::vector<Sha256Bytes> packedDigests(const CompactDocument& document) {
    std::vector<Sha256Bytes> digests(document.packed.size());
    std::vector<std::size_t> unhashed;  // read one number at a time, not in pieces: no digest yet
    std::size_t bytes = 0;
    for (std::size_t i = 0; i < document.packed.size(); ++i) {
        const PackedNumbers& packed = document.packed[i];
        if (packed.digest) {
            digests[i] = *packed.digest;
        } else {
            unhashed.push_back(i);
            bytes += packed.cells.size() * sizeof(packed.cells[0]);
        }
    }
    // Large ones hashed side by side where cores are idle (HelperThreads.h).
    shareWorkOnIdleCores(unhashed.size(), helpersFor(bytes, unhashed.size()), [&](std::size_t k) {
        const std::vector<std::uint32_t>& cells = document.packed[unhashed[k]].cells;
        digests[unhashed[k]] = cellsDigest(cells.data(), cells.size());
    });
    return digests;
}

std::string sceneDigest(const CompactDocument& document, const std::vector<Sha256Bytes>& packed,
                        std::string_view context) {
    Sha256 sha;
    // nlohmann keeps an object's members in key order: dump() is canonical.
    // A packed array stands in it as a binary placeholder naming its index.
    sha.add(document.root.dump());
    for (std::size_t i = 0; i < document.packed.size(); ++i) {
        const std::uint64_t header[2] = {document.packed[i].asIndices ? 1u : 0u, document.packed[i].size()};
        sha.add(header, sizeof header);
        sha.add(packed.at(i).data(), packed[i].size());
    }
    sha.add(context);
    return sha.hex();
}

std::string sceneDigest(const CompactDocument& document, std::string_view context) {
    return sceneDigest(document, packedDigests(document), context);
}

std::string sha256Hex(std::string_view bytes) {
    Sha256 sha;
    sha.add(bytes.data(), bytes.size());
    return sha.hex();
}

namespace {

// The digest of an array's cells (CellDigest.h): a packed array's where the
// bytes are the same (compared, never assumed), else hashed.
template <typename T>
Sha256Bytes arrayDigest(const std::vector<T>& values, const CompactDocument* document,
                        const std::vector<Sha256Bytes>* packed) {
    static_assert(sizeof(T) == sizeof(std::uint32_t), "a packed array's cells are 4 bytes");
    if (document && packed && !values.empty()) {
        for (std::size_t i = 0; i < document->packed.size() && i < packed->size(); ++i) {
            const std::vector<std::uint32_t>& cells = document->packed[i].cells;
            if (cells.size() == values.size() &&
                std::memcmp(cells.data(), values.data(), values.size() * sizeof(T)) == 0) {
                return (*packed)[i];
            }
        }
    }
    return cellsDigest(reinterpret_cast<const std::uint32_t*>(values.data()), values.size());
}

std::string meshDigestOf(const TriangleMesh& mesh, const CompactDocument* document,
                         const std::vector<Sha256Bytes>* packed) {
    Sha256 sha;
    // Each array as its length and its bytes' own digest.
    auto add = [&](const auto& values) {
        const std::uint64_t size = values.size();
        sha.add(&size, sizeof size);
        const Sha256Bytes digest = arrayDigest(values, document, packed);
        sha.add(digest.data(), digest.size());
    };
    add(mesh.positions);
    add(mesh.normals);
    add(mesh.indices);
    // What the GPU mesh holds besides: a mesh whose texture coordinates
    // differ is another mesh, though its positions be the same.
    add(mesh.texcoords);
    return sha.hex();
}

}  // namespace

std::string meshDigest(const TriangleMesh& mesh) { return meshDigestOf(mesh, nullptr, nullptr); }

std::string meshDigest(const TriangleMesh& mesh, const CompactDocument& document,
                       const std::vector<Sha256Bytes>& packed) {
    return meshDigestOf(mesh, &document, &packed);
}

}  // namespace phongd
