#pragma once
// The service's cache of encoded images, by scene digest: the same scene on
// the same build and GL renderer always draws the same bytes, so the second
// request for it is answered from here without a render. Least recently used
// entries go first once the bytes held pass the limit. Thread: any.
#include "LruMap.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace phongd {

struct CachedImage {
    std::vector<std::uint8_t> bytes;
    std::string contentType;
    std::string planHeader;     // Phongd-Plan
    std::string planWarning;    // Phongd-Warning; empty: none
    std::string verifiedHeader;  // Phongd-Verified-Error; empty: not verified
};

struct ImageCacheStats {
    std::uint64_t hits = 0;
    std::uint64_t misses = 0;
    std::uint64_t evictions = 0;
    std::size_t entries = 0;
    std::size_t bytes = 0;
    std::size_t limitBytes = 0;
};

class ImageCache {
public:
    explicit ImageCache(std::size_t limitBytes) : m_images(limitBytes) {}

    // A hit moves the entry to the front; a miss is counted.
    std::shared_ptr<const CachedImage> find(const std::string& digest);
    // Keeps the image unless it alone is over the limit (0: the cache is off).
    void insert(const std::string& digest, CachedImage image);
    ImageCacheStats stats() const;

private:
    static std::size_t cost(const std::string& digest, const CachedImage& image);

    mutable std::mutex m_mutex;
    LruMap<std::string, std::shared_ptr<const CachedImage>> m_images;  // costs in bytes
    std::uint64_t m_hits = 0, m_misses = 0, m_evictions = 0;
};

}  // namespace phongd
