#pragma once
// Mesh files made by the tests themselves: glTF assets written by tinygltf's
// own writer (.glb, and .gltf with its buffer as a data: URI), OBJ text, and
// scenes that carry them.
#include "Base64.h"
#include "Scene.h"
#include "TinyGltf.h"

#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace phongd::test {

// The file's geometry: positions, optional normals, indices (three a triangle).
struct MeshGeometry {
    std::vector<float> positions;
    std::vector<float> normals;
    std::vector<std::uint32_t> indices;
};

inline void appendBytes(std::vector<unsigned char>& buffer, const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), bytes, bytes + size);
}

inline int addAccessor(tinygltf::Model& model, std::size_t offset, std::size_t length, std::size_t count, int type,
                       int componentType, int target) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = length;
    view.target = target;
    model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    accessor.count = count;
    accessor.type = type;
    accessor.componentType = componentType;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

// One mesh of one TRIANGLES primitive (uint32 indices) in one buffer, under
// one node that `node` places (its translation, rotation, scale or matrix), in
// the one default scene. A baseColor gives the primitive a material.
inline tinygltf::Model gltfModel(const MeshGeometry& geometry, tinygltf::Node node = {},
                                 std::optional<std::vector<double>> baseColor = std::nullopt) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "phongd tests";
    tinygltf::Buffer buffer;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const std::size_t vertices = geometry.positions.size() / 3;
    appendBytes(buffer.data, geometry.positions.data(), geometry.positions.size() * sizeof(float));
    model.buffers.push_back(buffer);  // addAccessor reads buffer 0's size from the views only
    primitive.attributes["POSITION"] =
        addAccessor(model, 0, geometry.positions.size() * sizeof(float), vertices, TINYGLTF_TYPE_VEC3,
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
    // glTF requires POSITION's min and max.
    std::vector<double> lo(3, 1e30), hi(3, -1e30);
    for (std::size_t i = 0; i < geometry.positions.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], double(geometry.positions[i]));
        hi[i % 3] = std::max(hi[i % 3], double(geometry.positions[i]));
    }
    model.accessors.back().minValues = lo;
    model.accessors.back().maxValues = hi;
    std::vector<unsigned char>& data = model.buffers[0].data;
    if (!geometry.normals.empty()) {
        const std::size_t offset = data.size();
        appendBytes(data, geometry.normals.data(), geometry.normals.size() * sizeof(float));
        primitive.attributes["NORMAL"] = addAccessor(model, offset, geometry.normals.size() * sizeof(float), vertices,
                                                     TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                     TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    const std::size_t offset = data.size();
    appendBytes(data, geometry.indices.data(), geometry.indices.size() * sizeof(std::uint32_t));
    primitive.indices = addAccessor(model, offset, geometry.indices.size() * sizeof(std::uint32_t),
                                    geometry.indices.size(), TINYGLTF_TYPE_SCALAR,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    if (baseColor) {
        tinygltf::Material material;
        material.pbrMetallicRoughness.baseColorFactor = *baseColor;
        model.materials.push_back(material);
        primitive.material = 0;
    }
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

inline std::string writeGltf(const tinygltf::Model& model, bool binary) {
    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    writer.WriteGltfSceneToStream(&model, out, false, binary);
    return out.str();
}

inline std::string glbOf(const tinygltf::Model& model) { return writeGltf(model, true); }
inline std::string gltfTextOf(const tinygltf::Model& model) { return writeGltf(model, false); }

// A .gltf whose buffer 0 is the file `uri` (not a data: URI) and that
// file's bytes: an asset as it is most often shipped, in two files.
struct GltfFiles {
    std::string gltf;
    std::string bin;
};
inline GltfFiles gltfWithBufferFile(const tinygltf::Model& model, const std::string& uri) {
    GltfFiles files;
    files.gltf = gltfTextOf(model);
    const std::size_t start = files.gltf.find("\"data:application/octet-stream;base64,");
    const std::size_t end = files.gltf.find('"', start + 1);
    files.gltf.replace(start, end + 1 - start, "\"" + uri + "\"");
    files.bin.assign(model.buffers[0].data.begin(), model.buffers[0].data.end());
    return files;
}

// The numbers of a JSON array, comma-separated (an inline mesh's positions,
// normals or indices), floats to 9 digits so that they read back exactly.
template <typename T>
std::string jsonNumbers(const std::vector<T>& values) {
    std::ostringstream out;
    out.precision(9);
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
    return out.str();
}

// OBJ text: "v" lines, optional "vn" lines, "f" lines (1-based, v//vn where
// there are normals), and "mtllib"/"usemtl" lines where a material is named.
inline std::string objOf(const MeshGeometry& geometry, const std::string& material = "") {
    std::ostringstream out;
    out.precision(9);
    out << "# made by phongd's tests\n";
    if (!material.empty()) out << "mtllib scene.mtl\n";
    for (std::size_t i = 0; i < geometry.positions.size(); i += 3) {
        out << "v " << geometry.positions[i] << ' ' << geometry.positions[i + 1] << ' ' << geometry.positions[i + 2] << '\n';
    }
    for (std::size_t i = 0; i < geometry.normals.size(); i += 3) {
        out << "vn " << geometry.normals[i] << ' ' << geometry.normals[i + 1] << ' ' << geometry.normals[i + 2] << '\n';
    }
    if (!material.empty()) out << "usemtl " << material << '\n';
    const bool normals = !geometry.normals.empty();
    for (std::size_t t = 0; t < geometry.indices.size(); t += 3) {
        out << 'f';
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = geometry.indices[t + c] + 1;
            out << ' ' << v;
            if (normals) out << "//" << v;
        }
        out << '\n';
    }
    return out.str();
}

// A JSON string literal of text (quotes and escapes included).
inline std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\', out += c;
        else if (c == '\n') out += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out += escaped;
        } else out += c;
    }
    return out + "\"";
}

// A cube of side 1 about the origin: 8 shared corners, 12 triangles wound
// outward (counter-clockwise seen from outside).
inline MeshGeometry unitCube() {
    MeshGeometry cube;
    for (int i = 0; i < 8; ++i) {
        cube.positions.push_back((i & 1) ? 0.5f : -0.5f);
        cube.positions.push_back((i & 2) ? 0.5f : -0.5f);
        cube.positions.push_back((i & 4) ? 0.5f : -0.5f);
    }
    cube.indices = {0, 2, 3, 0, 3, 1,   // -z
                    4, 5, 7, 4, 7, 6,   // +z
                    0, 4, 6, 0, 6, 2,   // -x
                    1, 3, 7, 1, 7, 5,   // +x
                    0, 1, 5, 0, 5, 4,   // -y
                    2, 6, 7, 2, 7, 3};  // +y
    return cube;
}

// A UV sphere of `stacks` × 2·stacks quads, with exact unit normals: smooth,
// so Phong shading of it is close to the reference's interpolation.
inline MeshGeometry uvSphere(int stacks, float radius = 1.0f) {
    MeshGeometry sphere;
    const int slices = 2 * stacks;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i <= stacks; ++i) {
        const double theta = pi * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2.0 * pi * j / slices;
            const float n[3] = {float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                                float(std::sin(theta) * std::sin(phi))};
            for (int c = 0; c < 3; ++c) {
                sphere.normals.push_back(n[c]);
                sphere.positions.push_back(radius * n[c]);
            }
        }
    }
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const std::uint32_t a = std::uint32_t(i * (slices + 1) + j), b = a + 1;
            const std::uint32_t c = a + std::uint32_t(slices + 1), d = c + 1;
            // Counter-clockwise seen from outside: b is a step further round
            // (phi), c a step further down (theta).
            sphere.indices.insert(sphere.indices.end(), {a, b, d, a, d, c});
        }
    }
    return sphere;
}

}  // namespace phongd::test
