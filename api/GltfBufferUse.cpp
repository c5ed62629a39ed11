#include "GltfBufferUse.h"

#include <algorithm>

namespace phongd {

namespace {

unsigned long long componentBytes(unsigned long long componentType) {
    switch (componentType) {
    case 5120: case 5121: return 1;  // BYTE, UNSIGNED_BYTE
    case 5122: case 5123: return 2;  // SHORT, UNSIGNED_SHORT
    default: return 4;               // UNSIGNED_INT, FLOAT (and anything else: the larger count)
    }
}

unsigned long long componentsOf(std::string_view type) {
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 1;
}

// Saturating, so that absurd declared numbers cannot wrap into small ones.
unsigned long long product(unsigned long long a, unsigned long long b) {
    if (a != 0 && b > ~0ULL / a) return ~0ULL;
    return a * b;
}

}  // namespace

template <typename T>
T& GltfBufferUse::at(std::vector<T>& records, std::size_t index) {
    // The description pass bounds the records an asset may have (its cost).
    if (records.size() <= index) records.resize(index + 1);
    return records[index];
}

void GltfBufferUse::number(std::string_view section, std::size_t index, std::string_view field,
                           unsigned long long value) {
    if (section == "accessors") {
        if (field == "bufferView") at(m_accessors, index).bufferView = value;
        if (field == "count") at(m_accessors, index).count = value;
        if (field == "componentType") at(m_accessors, index).componentType = value;
    } else if (section == "bufferViews") {
        if (field == "buffer") at(m_views, index).buffer = value;
        if (field == "byteLength") at(m_views, index).byteLength = value;
        if (field == "byteStride") at(m_views, index).byteStride = value;
    } else if (section == "buffers") {
        if (field == "byteLength") at(m_buffers, index).byteLength = value;
    } else if (section == "images" && field == "bufferView") {
        m_imageViews.push_back(value);
    }
}

void GltfBufferUse::string(std::string_view section, std::size_t index, std::string_view field,
                           std::string_view value) {
    if (section == "accessors" && field == "type") at(m_accessors, index).components = componentsOf(value);
    if (section == "buffers" && field == "uri" && value.rfind("data:", 0) == 0) {
        Buffer& buffer = at(m_buffers, index);
        buffer.dataUri = true;
        const std::size_t comma = value.find(',');
        const std::size_t payload = comma == std::string_view::npos ? value.size() : value.size() - comma - 1;
        buffer.dataBytes = payload / 4 * 3 + payload % 4;
    }
}

std::optional<std::string> GltfBufferUse::unusedDataBuffer() const {
    // What each view's readers use of it, never more than the view declares.
    std::vector<unsigned long long> viewUse(m_views.size(), 0);
    for (const Accessor& accessor : m_accessors) {
        if (!accessor.bufferView || *accessor.bufferView >= m_views.size()) continue;
        const View& view = m_views[*accessor.bufferView];
        const unsigned long long element = product(accessor.components, componentBytes(accessor.componentType));
        const unsigned long long span = product(accessor.count, std::max(element, view.byteStride));
        unsigned long long& use = viewUse[*accessor.bufferView];
        use = std::min(view.byteLength, std::max(use, span));
    }
    for (std::size_t image : m_imageViews) {
        if (image < m_views.size()) viewUse[image] = m_views[image].byteLength;
    }
    std::vector<unsigned long long> bufferUse(m_buffers.size(), 0);
    for (std::size_t v = 0; v < m_views.size(); ++v) {
        if (m_views[v].buffer && *m_views[v].buffer < m_buffers.size()) {
            unsigned long long& use = bufferUse[*m_views[v].buffer];
            use = std::min(~0ULL - viewUse[v], use) + viewUse[v];
        }
    }
    for (std::size_t b = 0; b < m_buffers.size(); ++b) {
        const Buffer& buffer = m_buffers[b];
        if (!buffer.dataUri) continue;
        const unsigned long long held = std::max(buffer.byteLength, buffer.dataBytes);
        if (held > bufferUse[b] && held - bufferUse[b] > kGltfUnusedBufferSlack) {
            return "buffers[" + std::to_string(b) + "] holds " + std::to_string(held) +
                   " bytes, but its accessors and images use " + std::to_string(bufferUse[b]) +
                   ": a data: buffer may hold at most " + std::to_string(kGltfUnusedBufferSlack) +
                   " bytes more than is read from it";
        }
    }
    return std::nullopt;
}

}  // namespace phongd
