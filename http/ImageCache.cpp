#include "ImageCache.h"

namespace phongd {

std::size_t ImageCache::cost(const std::string& digest, const CachedImage& image) {
    // The bytes and their headers, and a round figure for the bookkeeping.
    constexpr std::size_t kOverhead = 256;
    return image.bytes.size() + image.contentType.size() + image.planHeader.size() + image.planWarning.size() +
           image.verifiedHeader.size() + digest.size() + kOverhead;
}

std::shared_ptr<const CachedImage> ImageCache::find(const std::string& digest) {
    std::lock_guard<std::mutex> lock(m_mutex);
    const std::shared_ptr<const CachedImage>* held = m_images.find(digest);
    if (!held) {
        ++m_misses;
        return nullptr;
    }
    ++m_hits;
    return *held;
}

void ImageCache::insert(const std::string& digest, CachedImage image) {
    const std::size_t bytes = cost(digest, image);
    if (bytes > m_images.limit()) return;  // not even made into a shared image
    auto shared = std::make_shared<const CachedImage>(std::move(image));
    std::lock_guard<std::mutex> lock(m_mutex);
    // Two requests that rendered it at once: the first is kept.
    m_evictions += m_images.insert(digest, std::move(shared), bytes).evicted;
}

ImageCacheStats ImageCache::stats() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return {m_hits, m_misses, m_evictions, m_images.size(), m_images.cost(), m_images.limit()};
}

}  // namespace phongd
