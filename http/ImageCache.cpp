#include "ImageCache.h"

namespace phongd {

std::size_t ImageCache::cost(const Entry& entry) {
    // The bytes and their headers, and a round figure for the bookkeeping.
    constexpr std::size_t kOverhead = 256;
    const CachedImage& image = *entry.image;
    return image.bytes.size() + image.contentType.size() + image.planHeader.size() + image.planWarning.size() +
           image.verifiedHeader.size() + entry.digest.size() + kOverhead;
}

std::shared_ptr<const CachedImage> ImageCache::find(const std::string& digest) {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto found = m_byDigest.find(digest);
    if (found == m_byDigest.end()) {
        ++m_misses;
        return nullptr;
    }
    ++m_hits;
    m_order.splice(m_order.begin(), m_order, found->second);
    return found->second->image;
}

void ImageCache::insert(const std::string& digest, CachedImage image) {
    Entry entry{digest, std::make_shared<const CachedImage>(std::move(image))};
    const std::size_t bytes = cost(entry);
    if (bytes > m_limit) return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_byDigest.count(digest)) return;  // two requests rendered it at once: the first is kept
    while (m_bytes + bytes > m_limit && !m_order.empty()) {
        m_bytes -= cost(m_order.back());
        m_byDigest.erase(m_order.back().digest);
        m_order.pop_back();
        ++m_evictions;
    }
    m_order.push_front(std::move(entry));
    m_byDigest[digest] = m_order.begin();
    m_bytes += bytes;
}

ImageCacheStats ImageCache::stats() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return {m_hits, m_misses, m_evictions, m_order.size(), m_bytes, m_limit};
}

}  // namespace phongd
