#pragma once
// How many bytes of each glTF buffer its accessors (and images) use, from the
// numbers the asset's JSON declares, before any buffer is decoded.
//
// A .gltf carries its buffers as base64 data: URIs, which tinygltf decodes in
// full whether or not anything reads them; an asset whose buffer holds far more
// than its accessors read makes phongd decode bytes it will never draw. The
// description pass (GltfLoader.cpp) feeds the members it meets here, and the
// loader refuses a data: buffer larger than its use by more than
// kGltfUnusedBufferSlack before tinygltf reads it.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

// Padding, alignment and a small unused tail are normal in exported assets.
constexpr std::size_t kGltfUnusedBufferSlack = std::size_t(1) << 20;

class GltfBufferUse {
public:
    // A non-negative integer member of a top-level record, as
    // ("accessors", 3, "count", 100); members the accounting needs no are ignored.
    void number(std::string_view section, std::size_t index, std::string_view field, unsigned long long value);
    // A string member: an accessor's "type", a buffer's "uri".
    void string(std::string_view section, std::size_t index, std::string_view field, std::string_view value);

    // The first data: buffer that holds more than kGltfUnusedBufferSlack
    // bytes beyond what the accessors and images use, in words; nullopt if none.
    std::optional<std::string> unusedDataBuffer() const;

private:
    struct Accessor {
        std::optional<std::size_t> bufferView;
        unsigned long long count = 0;
        unsigned long long componentType = 0;
        unsigned long long components = 1;  // from "type": SCALAR 1, VEC3 3, MAT4 16, …
    };
    struct View {
        std::optional<std::size_t> buffer;
        unsigned long long byteLength = 0;
        unsigned long long byteStride = 0;
    };
    struct Buffer {
        unsigned long long byteLength = 0;
        unsigned long long dataBytes = 0;  // what its data: URI decodes to
        bool dataUri = false;
    };
    template <typename T>
    static T& at(std::vector<T>& records, std::size_t index);

    std::vector<Accessor> m_accessors;
    std::vector<View> m_views;
    std::vector<Buffer> m_buffers;
    std::vector<std::size_t> m_imageViews;
};

}  // namespace phongd
