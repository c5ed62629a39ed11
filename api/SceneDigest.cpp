#include "SceneDigest.h"

#include <openssl/evp.h>

#include <memory>
#include <stdexcept>

namespace phongd {

namespace {

class Sha256 {
public:
    Sha256() : m_context(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
        if (!m_context || EVP_DigestInit_ex(m_context.get(), EVP_sha256(), nullptr) != 1) {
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
    std::string hex() {
        unsigned char digest[EVP_MAX_MD_SIZE];
        unsigned int length = 0;
        EVP_DigestFinal_ex(m_context.get(), digest, &length);
        static const char* digits = "0123456789abcdef";
        std::string text;
        for (unsigned int i = 0; i < length; ++i) {
            text += digits[digest[i] >> 4];
            text += digits[digest[i] & 15];
        }
        return text;
    }

private:
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> m_context;
};

}  // namespace

std::string sceneDigest(const CompactDocument& document, std::string_view context) {
    Sha256 sha;
    // nlohmann keeps an object's members in key order: dump() is canonical.
    // A packed array stands in it as a binary placeholder naming its index.
    sha.add(document.root.dump());
    for (const PackedNumbers& packed : document.packed) {
        const std::uint64_t header[2] = {packed.asIndices ? 1u : 0u, packed.size()};
        sha.add(header, sizeof header);
        // The cells' bytes in one update: the same bytes as cell by cell, so the same digest.
        sha.add(packed.cells.data(), packed.cells.size() * sizeof(packed.cells[0]));
    }
    sha.add(context);
    return sha.hex();
}

std::string sha256Hex(std::string_view bytes) {
    Sha256 sha;
    sha.add(bytes.data(), bytes.size());
    return sha.hex();
}

std::string meshDigest(const TriangleMesh& mesh) {
    Sha256 sha;
    // One update per array, length first: hashing element by element would cost more than the hash.
    auto add = [&](const auto& values) {
        const std::uint64_t size = values.size();
        sha.add(&size, sizeof size);
        sha.add(values.data(), values.size() * sizeof(values[0]));
    };
    add(mesh.positions);
    add(mesh.normals);
    add(mesh.indices);
    // What the GPU mesh holds besides: a mesh whose texture coordinates
    // differ is another mesh, though its positions be the same.
    add(mesh.texcoords);
    return sha.hex();
}

}  // namespace phongd
