#include "CellDigest.h"

#include <openssl/evp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace phongd {

const EVP_MD* sha256Algorithm() {
    // Freed at exit before OpenSSL's own clean-up, which the fetch registered first.
    static const std::unique_ptr<EVP_MD, void (*)(EVP_MD*)> algorithm(EVP_MD_fetch(nullptr, "SHA256", nullptr),
                                                                       EVP_MD_free);
    if (!algorithm) throw std::runtime_error("SHA-256 is not available");
    return algorithm.get();
}

Sha256Bytes sha256Of(const void* bytes, std::size_t size) {
    Sha256Bytes digest{};
    unsigned int length = 0;
    if (EVP_Digest(bytes, size, digest.data(), &length, sha256Algorithm(), nullptr) != 1) {
        throw std::runtime_error("SHA-256 is not available");
    }
    return digest;
}

Sha256Bytes cellsDigestOfBlocks(const std::vector<Sha256Bytes>& blockDigests) {
    return sha256Of(blockDigests.data(), blockDigests.size() * sizeof(Sha256Bytes));
}

Sha256Bytes cellsDigest(const std::uint32_t* cells, std::size_t count) {
    std::vector<Sha256Bytes> blocks;
    blocks.reserve((count + kDigestBlockCells - 1) / kDigestBlockCells);
    for (std::size_t first = 0; first < count; first += kDigestBlockCells) {
        const std::size_t size = std::min(kDigestBlockCells, count - first);
        blocks.push_back(sha256Of(cells + first, size * sizeof(cells[0])));
    }
    return cellsDigestOfBlocks(blocks);
}

}  // namespace phongd
