#include "SceneParser.h"

#include "Base64.h"
#include "CameraFit.h"
#include "CompactJson.h"
#include "SceneDigest.h"
#include "FieldReader.h"
#include "GltfLoader.h"
#include "LimitTable.h"
#include "MeshDigestMemo.h"
#include "MeshStore.h"
#include "ObjLoader.h"
#include "SceneNames.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <type_traits>

namespace phongd {

using nlohmann::json;

const char* toString(ShadingMethod method) {
    const char* name = NameTable<ShadingMethod>(kShadingMethodNames).nameOf(method);
    return name ? name : "?";
}

namespace {

// Reflectances (ka, kd, ks, Od, Os) live in [0, 1]; intensities only need to be ≥ 0.
const Range kReflectance = Range::unit();
const Range kIntensity = Range::atLeast(0.0);

void locate(std::string_view text, std::size_t byte, SyntaxError& error) {
    error.byte = byte;
    error.line = 1;
    error.column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++error.line;
            error.column = 1;
        } else {
            ++error.column;
        }
    }
}

// The document being read: its packed number arrays (CompactJson.h).
thread_local const CompactDocument* t_document = nullptr;

// The files of the scene being read (a mesh's "file"), set by parseScene.
const EmptyFileSet kNoFiles;
thread_local const FileSet* t_files = nullptr;

// The files a scene reads, each with the digest of its bytes, so that the
// scene's digest covers them: two requests with one scene document and
// different files are different scenes.
class RecordedFileSet final : public FileSet {
public:
    explicit RecordedFileSet(const FileSet& files) : m_files(files) {}

    const std::string* find(std::string_view name, std::string& problem) const override {
        const std::string* bytes = m_files.find(name, problem);
        if (bytes) {
            auto read = m_read.find(name);
            if (read == m_read.end()) read = m_read.emplace(std::string(name), sha256Hex(*bytes)).first;
            m_lookups += "\n" + read->first + "\n" + read->second;
        }
        return bytes;
    }
    // Names and digests of the files read, in name order.
    std::string digests() const {
        std::string text;
        for (const auto& [name, digest] : m_read) text += "\n" + name + "\n" + digest;
        return text;
    }
    // Every lookup that found a file, in order, as its name and digest: from
    // a mark taken before a mesh file is read, what that mesh was read from.
    std::size_t lookupMark() const { return m_lookups.size(); }
    std::string lookupsSince(std::size_t mark) const { return m_lookups.substr(mark); }

private:
    const FileSet& m_files;
    mutable std::map<std::string, std::string, std::less<>> m_read;
    mutable std::string m_lookups;
};
thread_local const RecordedFileSet* t_recorded = nullptr;  // t_files, where parseScene set it

TessellationLevel readTessellation(FieldReader& reader, const char* key, const Limits& limits,
                                   TessellationLevel fallback) {
    const json* value = reader.field(key);
    if (!value) return fallback;
    if (value->is_string() && value->get_ref<const std::string&>() == "auto") return std::nullopt;
    if (value->is_number()) {
        const double level = value->get<double>();
        if (std::floor(level) == level && level >= 1 && level <= limits.maxTessellationLevel) {
            return static_cast<int>(level);
        }
    }
    reader.problems().add(reader.pointerOf(key), "must be \"auto\" or an integer in [1, " +
                                                     std::to_string(limits.maxTessellationLevel) + "]");
    return fallback;
}

// An object's own method. "reference" renders a whole scene, so it is only
// accepted in /render/shading.
std::optional<ShadingMethod> readObjectShading(FieldReader& reader) {
    if (!reader.has("shading")) {
        reader.field("shading");
        return std::nullopt;
    }
    const json* value = reader.field("shading");
    if (value->is_string() && value->get_ref<const std::string&>() == "reference") {
        reader.problems().add(reader.pointerOf("shading"),
                              "\"reference\" renders the whole scene: set it in /render/shading");
        return std::nullopt;
    }
    return reader.choice("shading", kObjectShadingNames, ShadingMethod::Auto);
}

void readImage(FieldReader reader, Scene& scene, const Limits& limits) {
    ImageOptions& image = scene.image;
    image.width = reader.integer("width", image.width, 1, limits.maxWidth);
    image.height = reader.integer("height", image.height, 1, limits.maxHeight);
    if (static_cast<long long>(image.width) * image.height > limits.maxPixels) {
        reader.problems().add(reader.pointerOf("height"),
                              "width × height must be <= " + std::to_string(limits.maxPixels) + " pixels");
    }
    image.background = reader.color("background", image.background, kIntensity);
    image.samples = reader.integer("samples", image.samples, 1, limits.maxSamples);
    if (image.samples != 1 && image.samples != 2 && image.samples != 4 && image.samples != 8) {
        reader.problems().add(reader.pointerOf("samples"), "must be 1, 2, 4 or 8");
    }
    image.formatGiven = reader.has("format");
    image.format = reader.choice<ImageFormat>("format", kImageFormatNames, image.format);
    image.encoding = reader.choice<Encoding>("encoding", kEncodingNames, image.encoding);
    if (image.format == ImageFormat::Exr && image.encoding != Encoding::Linear) {
        reader.problems().add(reader.pointerOf("encoding"),
                              "EXR stores linear intensity: encoding must be \"linear\"");
    }
    reader.finish();
}

// "fit" (CameraFit.h): set, the camera is moved once the objects are read.
struct CameraFitRequest {
    std::optional<double> margin;
    bool positionGiven = false;
};

void readCameraFit(FieldReader& reader, CameraFitRequest& fit) {
    const json* value = reader.field("fit");
    if (!value) return;
    if (value->is_boolean()) {
        if (reader.boolean("fit", false)) fit.margin = kFitMargin;
    } else {
        fit.margin = reader.number("fit", kFitMargin, {0.0, 100.0});
    }
    if (!fit.margin) return;
    fit.positionGiven = reader.has("position");
    for (const char* decided : {"near", "far", "height"}) {
        if (reader.has(decided)) reader.problems().add(reader.pointerOf(decided), "is set by fit, from the bounds: leave it out");
    }
    if (!fit.positionGiven && reader.has("target")) {
        reader.problems().add(reader.pointerOf("target"),
                              "needs a position beside it with fit (they give the direction to keep); without "
                              "either, fit looks along its default direction");
    }
}

void readCamera(FieldReader reader, Camera& camera, CameraFitRequest& fit) {
    readCameraFit(reader, fit);
    camera.projection = reader.choice<Projection>("projection", kProjectionNames, camera.projection);
    camera.position = reader.vec3("position", camera.position);
    camera.target = reader.vec3("target", camera.target);
    camera.up = reader.vec3("up", camera.up);
    camera.fovY = reader.number("fov_y", camera.fovY, {0.0, 180.0, true, true});
    camera.height = reader.number("height", camera.height, Range::above(0.0));
    camera.nearPlane = reader.number("near", camera.nearPlane, Range::above(0.0));
    camera.farPlane = reader.number("far", camera.farPlane, Range::above(0.0));
    if (camera.farPlane <= camera.nearPlane) {
        reader.problems().add(reader.pointerOf("far"), "must be greater than near");
    }
    // A look-at camera needs a basis: a view direction and an up not parallel to it.
    const glm::dvec3 view = camera.target - camera.position;
    const double viewLength = glm::length(view);
    if (viewLength == 0.0) {
        reader.problems().add(reader.pointerOf("target"), "must differ from position");
    } else if (glm::length(glm::cross(view / viewLength, camera.up)) <= 1e-9 * glm::length(camera.up)) {
        reader.problems().add(reader.pointerOf("up"), "must not be zero or parallel to the view direction");
    }
    reader.finish();
}

Attenuation readAttenuation(FieldReader& reader) {
    Attenuation attenuation;
    const json* value = reader.field("attenuation");
    if (!value) return attenuation;
    const std::string pointer = reader.pointerOf("attenuation");
    if (!value->is_array() || value->size() != 3) {
        reader.problems().add(pointer, "must be an array of 3 numbers [a0, a1, a2]");
        return attenuation;
    }
    double coefficients[3] = {1.0, 0.0, 0.0};
    for (int i = 0; i < 3; ++i) {
        const json& c = (*value)[i];
        if (!c.is_number() || !std::isfinite(c.get<double>()) || c.get<double>() < 0.0 ||
            c.get<double>() > double(std::numeric_limits<float>::max())) {
            reader.problems().add(pointer + "/" + std::to_string(i), "must be a finite number >= 0");
        } else {
            coefficients[i] = c.get<double>();
        }
    }
    return {coefficients[0], coefficients[1], coefficients[2]};
}

glm::dvec3 readDirection(FieldReader& reader, const char* key, glm::dvec3 fallback) {
    const glm::dvec3 direction = reader.vec3(key, fallback);
    if (glm::length(direction) == 0.0) reader.problems().add(reader.pointerOf(key), "must not be zero");
    return direction;
}

std::optional<Light> readLight(FieldReader reader, const Limits& limits) {
    const std::optional<LightType> type = reader.choice<LightType>("type", kLightTypeNames);
    if (!reader.has("type")) reader.problems().add(reader.pointerOf("type"), "is required");
    if (!type) return std::nullopt;  // no type: its other fields cannot be checked
    std::optional<Light> light;
    switch (*type) {
    case LightType::Point: {
        PointLight point;
        point.position = reader.vec3("position", point.position);
        point.intensity = reader.color("intensity", point.intensity, kIntensity);
        point.attenuation = readAttenuation(reader);
        light = point;
        break;
    }
    case LightType::Directional: {
        DirectionalLight directional;
        directional.direction = readDirection(reader, "direction", directional.direction);
        directional.intensity = reader.color("intensity", directional.intensity, kIntensity);
        light = directional;
        break;
    }
    case LightType::Spot: {
        SpotLight spot;
        spot.position = reader.vec3("position", spot.position);
        spot.direction = readDirection(reader, "direction", spot.direction);
        spot.cutoff = reader.number("cutoff", spot.cutoff, {0.0, 90.0, true, false});
        spot.exponent = reader.number("exponent", spot.exponent, Range::atLeast(0.0));
        spot.intensity = reader.color("intensity", spot.intensity, kIntensity);
        spot.attenuation = readAttenuation(reader);
        light = spot;
        break;
    }
    case LightType::Area: {
        AreaLight area;
        area.shape = reader.choice<AreaLight::Shape>("shape", kAreaShapeNames, area.shape);
        area.center = reader.vec3("center", area.center);
        if (area.shape == AreaLight::Shape::Rect) {
            area.u = reader.vec3("u", area.u);
            area.v = reader.vec3("v", area.v);
            if (glm::length(glm::cross(area.u, area.v)) == 0.0) {
                reader.problems().add(reader.pointerOf("v"), "u and v must be non-zero and not parallel");
            }
        } else {
            area.normal = readDirection(reader, "normal", area.normal);
            area.radius = reader.number("radius", area.radius, Range::above(0.0));
        }
        area.intensity = reader.color("intensity", area.intensity, kIntensity);
        area.attenuation = readAttenuation(reader);
        if (const json* samples = reader.field("samples"); samples && samples->is_string() &&
                                                           samples->get_ref<const std::string&>() == "auto") {
            area.samples = std::nullopt;
        } else if (samples) {
            area.samples = reader.integer("samples", 16, 1, limits.maxAreaLightSamples);
        }
        light = area;
        break;
    }
    }
    reader.finish();
    return light;
}

// Each field given overrides base: phongd's defaults, or a mesh file's material.
Material readMaterial(FieldReader reader, Material base) {
    Material material = base;
    material.color = reader.color("color", material.color, kReflectance);
    if (reader.has("color")) material.colorTexture = nullptr;  // the colour asked for, not the file's texture
    material.ka = reader.number("ka", material.ka, kReflectance);
    material.kd = reader.number("kd", material.kd, kReflectance);
    material.ks = reader.number("ks", material.ks, kReflectance);
    material.shininess = reader.number("shininess", material.shininess, Range::atLeast(0.0));
    material.specularColor = reader.color("specular_color", material.specularColor, kReflectance);
    reader.finish();
    return material;
}

// A scene's "material" on a mesh of several parts: each field it gives
// replaces that field in every part (`given` holds the fields read). A colour
// given replaces the base-colour texture too: the scene asked for that colour.
void overrideParts(const json& fields, const Material& given, std::vector<MeshPart>& parts) {
    for (MeshPart& part : parts) {
        Material& m = part.material;
        if (fields.contains("color")) {
            m.color = given.color;
            m.colorTexture = nullptr;
        }
        if (fields.contains("ka")) m.ka = given.ka;
        if (fields.contains("kd")) m.kd = given.kd;
        if (fields.contains("ks")) m.ks = given.ks;
        if (fields.contains("shininess")) m.shininess = given.shininess;
        if (fields.contains("specular_color")) m.specularColor = given.specularColor;
    }
}

// "transform": {"translate", "rotate" (degrees about x, then y, then z), "scale"}
// or {"matrix": 16 numbers, row by row}. The result maps object to world space.
glm::dmat4 readTransform(FieldReader reader) {
    glm::dmat4 worldFromObject(1.0);
    if (reader.has("matrix")) {
        const json* value = reader.field("matrix");
        const std::string pointer = reader.pointerOf("matrix");
        // Each field given beside the matrix is the problem, once, at its own
        // pointer: marked read, so that finish() does not also call it unknown.
        for (const char* other : {"translate", "rotate", "scale"}) {
            if (reader.field(other)) {
                reader.problems().add(reader.pointerOf(other),
                                      "cannot be given with matrix: a transform is translate, rotate and scale, or a matrix");
            }
        }
        if (!value->is_array() || value->size() != 16) {
            reader.problems().add(pointer, "must be an array of 16 numbers, row by row");
        } else {
            bool numbers = true;
            for (int i = 0; i < 16; ++i) {
                const json& m = (*value)[i];
                // The GL path computes in float: an entry that overflows float is not usable.
                if (!m.is_number()) {
                    reader.problems().add(pointer + "/" + std::to_string(i), "must be a number");
                    numbers = false;
                } else if (!std::isfinite(m.get<double>()) ||
                           std::fabs(m.get<double>()) > double(std::numeric_limits<float>::max())) {
                    reader.problems().add(pointer + "/" + std::to_string(i), "must be finite as a 32-bit float");
                    numbers = false;
                } else {
                    worldFromObject[i % 4][i / 4] = m.get<double>();  // glm is column-major
                }
            }
            if (numbers) {
                const glm::dvec4 lastRow = glm::row(worldFromObject, 3);
                if (lastRow != glm::dvec4(0.0, 0.0, 0.0, 1.0)) {
                    reader.problems().add(pointer, "must be affine: its last row must be [0, 0, 0, 1]");
                } else if (std::fabs(glm::determinant(glm::dmat3(worldFromObject))) < 1e-12) {
                    reader.problems().add(pointer, "must be invertible");
                }
            }
        }
        reader.finish();
        return worldFromObject;
    }
    const glm::dvec3 translate = reader.vec3("translate", glm::dvec3(0.0));
    const glm::dvec3 rotate = reader.vec3("rotate", glm::dvec3(0.0));
    glm::dvec3 scale(1.0);
    if (reader.has("scale") && reader.field("scale")->is_number()) {
        scale = glm::dvec3(reader.number("scale", 1.0, Range::any()));
    } else {
        scale = reader.vec3("scale", scale);
    }
    if (scale.x == 0.0 || scale.y == 0.0 || scale.z == 0.0) {
        reader.problems().add(reader.pointerOf("scale"), "must not be zero in any axis");
    }
    worldFromObject = glm::translate(worldFromObject, translate);
    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.z), glm::dvec3(0, 0, 1));
    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.y), glm::dvec3(0, 1, 0));
    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.x), glm::dvec3(1, 0, 0));
    worldFromObject = glm::scale(worldFromObject, scale);
    reader.finish();
    return worldFromObject;
}

// The same checks as readNumberArray's, on an array packed as it was read.
template <typename T>
bool readPackedArray(FieldReader& reader, const std::string& pointer, const PackedNumbers& packed,
                     std::vector<T>& out, std::size_t maxCount) {
    if (packed.size() > maxCount) {
        reader.problems().add(pointer, "must have at most " + std::to_string(maxCount) + " elements");
        return false;
    }
    if constexpr (std::is_integral_v<T>) {
        if (!packed.asIndices) {
            // Packed as an index while every element is one; T is uint32.
            for (std::size_t i : packed.nonIndices) {
                reader.problems().add(pointer + "/" + std::to_string(i),
                                      "must be an integer in [0, " + std::to_string(std::numeric_limits<T>::max()) + "]");
            }
            return false;
        }
        out.assign(packed.cells.begin(), packed.cells.end());
        return true;
    } else {
        if (!packed.asIndices) {
            // Float bits already, most often all finite (an exponent not all
            // ones): one copy, instead of a conversion of each element.
            bool allFinite = true;
            for (const std::uint32_t cell : packed.cells) allFinite &= (cell & 0x7f800000u) != 0x7f800000u;
            if (allFinite) {
                static_assert(sizeof(T) == sizeof(std::uint32_t), "a float array's element is a packed cell");
                out.resize(packed.size());
                std::memcpy(out.data(), packed.cells.data(), packed.size() * sizeof(T));
                return true;
            }
        }
        out.reserve(packed.size());
        bool ok = true;
        for (std::size_t i = 0; i < packed.size(); ++i) {
            const float element = packed.asFloat(i);
            if (!std::isfinite(element)) {
                reader.problems().add(pointer + "/" + std::to_string(i), "must be finite as a 32-bit float");
                ok = false;
                continue;
            }
            out.push_back(static_cast<T>(element));
        }
        return ok;
    }
}

// What a mesh array's element that is no number is told: most often an array
// per vertex ([[x, y, z], …]), where the format wants the numbers flat.
std::string notANumber(const nlohmann::json& element) {
    if (element.is_array()) return "must be a number: the array is flat, x, y, z, x, y, z, …, not one array per vertex";
    return "must be a number";
}

// Reads a flat array of numbers: integers in T's range where T is integral
// (4294967296 as a uint32 index would wrap to 0), else numbers finite as a
// 32-bit float. Builds a pointer string only for a bad element, so a mesh of
// a million floats costs no million strings.
template <typename T>
bool readNumberArray(FieldReader& reader, const char* key, std::vector<T>& out, std::size_t maxCount) {
    const json* value = reader.field(key);
    if (!value) return true;
    const std::string pointer = reader.pointerOf(key);
    if (const PackedNumbers* packed = t_document ? t_document->numbers(*value) : nullptr) {
        return readPackedArray(reader, pointer, *packed, out, maxCount);
    }
    if (!value->is_array()) {
        reader.problems().add(pointer, "must be an array of numbers");
        return false;
    }
    if (value->size() > maxCount) {
        reader.problems().add(pointer, "must have at most " + std::to_string(maxCount) + " elements");
        return false;
    }
    out.reserve(value->size());
    bool ok = true;
    for (std::size_t i = 0; i < value->size(); ++i) {
        const json& element = (*value)[i];
        if constexpr (std::is_integral_v<T>) {
            const bool whole = element.is_number_unsigned() ||
                               (element.is_number_integer() && element.get<long long>() >= 0);
            if (!element.is_number()) {
                reader.problems().add(pointer + "/" + std::to_string(i), notANumber(element));
                ok = false;
                continue;
            }
            if (!whole || element.get<unsigned long long>() > std::numeric_limits<T>::max()) {
                reader.problems().add(pointer + "/" + std::to_string(i),
                                      "must be an integer in [0, " + std::to_string(std::numeric_limits<T>::max()) + "]");
                ok = false;
                continue;
            }
            out.push_back(static_cast<T>(element.get<unsigned long long>()));
        } else {
            if (!element.is_number()) {
                reader.problems().add(pointer + "/" + std::to_string(i), notANumber(element));
                ok = false;
                continue;
            }
            if (!std::isfinite(element.get<double>()) ||
                std::fabs(element.get<double>()) > double(std::numeric_limits<float>::max())) {
                reader.problems().add(pointer + "/" + std::to_string(i), "must be finite as a 32-bit float");
                ok = false;
                continue;
            }
            out.push_back(static_cast<T>(element.get<double>()));
        }
    }
    return ok;
}

// "gltf" (base64 of a .glb or a .gltf) or "obj" (text, with "mtl"): the
// file's mesh, and its material as the base of the object's.
TriangleMesh readMeshFile(FieldReader& reader, const Limits& limits, Material& material) {
    const bool gltf = reader.has("gltf");
    const char* key = gltf ? "gltf" : "obj";
    for (const char* inline_field : {"positions", "normals", "indices"}) {
        if (reader.field(inline_field)) {
            reader.problems().add(reader.pointerOf(inline_field), std::string("cannot be combined with ") + key);
        }
    }
    if (gltf && reader.field("obj")) reader.problems().add(reader.pointerOf("obj"), "cannot be combined with gltf");
    if (gltf && reader.has("mtl")) reader.problems().add(reader.pointerOf("mtl"), "belongs with obj, not gltf");
    auto text = [&](const char* field) -> std::optional<std::string_view> {
        const json* value = reader.field(field);
        if (!value) return std::nullopt;
        if (!value->is_string()) {
            reader.problems().add(reader.pointerOf(field), "must be a string");
            return std::nullopt;
        }
        return std::string_view(value->get_ref<const std::string&>());
    };
    const std::optional<std::string_view> file = text(key);
    const std::optional<std::string_view> mtl = text("mtl");
    if (!file) return {};
    LoadedMesh loaded;
    if (gltf) {
        const std::optional<std::string> bytes = decodeBase64(*file);
        if (!bytes) {
            reader.problems().add(reader.pointerOf("gltf"), "must be the base64 (RFC 4648) of a .glb or a .gltf");
            return {};
        }
        loaded = loadGltf(*bytes, limits);
    } else {
        if (reader.has("mtl") && !mtl) return {};
        loaded = loadObj(*file, mtl, limits);
    }
    if (loaded.problem) {
        reader.problems().add(reader.pointerOf(loaded.problem->field.c_str()), loaded.problem->detail);
        return {};
    }
    if (loaded.material) material = *loaded.material;
    return std::move(loaded.mesh);
}

// "file": the name of a .gltf, .glb or .obj of the scene's file set, read
// with the files it refers to; its material is the base of the object's.
TriangleMesh readNamedMeshFile(FieldReader& reader, const Limits& limits, Material& material) {
    const std::string pointer = reader.pointerOf("file");
    for (const char* other : {"positions", "normals", "indices", "gltf", "obj", "mtl"}) {
        if (reader.field(other)) reader.problems().add(reader.pointerOf(other), "cannot be combined with file");
    }
    const json* value = reader.field("file");
    if (!value->is_string()) {
        reader.problems().add(pointer, "must be a string: the name of a file sent with the scene");
        return {};
    }
    const std::string& name = value->get_ref<const std::string&>();
    if (auto problem = fileNameProblem(name)) {
        reader.problems().add(pointer, "the name " + *problem);
        return {};
    }
    std::string extension = name.substr(std::min(name.size(), name.rfind('.')));
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".gltf" && extension != ".glb" && extension != ".obj") {
        reader.problems().add(pointer, "must name a .gltf, .glb or .obj file");
        return {};
    }
    const FileSet& files = t_files ? *t_files : static_cast<const FileSet&>(kNoFiles);
    const std::size_t lookupMark = t_recorded ? t_recorded->lookupMark() : 0;
    std::string why;
    const std::string* bytes = files.find(name, why);
    if (!bytes) {
        reader.problems().add(pointer, "names the file \"" + name + "\", which is not among the scene's files" +
                                           (why.empty() ? "" : ": " + why));
        return {};
    }
    LoadedMesh loaded = extension == ".obj" ? loadObj(*bytes, files, name, limits) : loadGltf(*bytes, files, name, limits);
    if (loaded.problem) {
        reader.problems().add(pointer, name + " " + loaded.problem->detail);
        return {};
    }
    // A file whose every face is a line or a point (collinear corners) draws
    // nothing: refused as a file of points and lines is.
    const std::vector<float>& p = loaded.mesh.positions;
    const std::vector<std::uint32_t>& corners = loaded.mesh.indices;
    bool anyArea = false;
    for (std::size_t t = 0; t + 2 < corners.size() && !anyArea; t += 3) {
        auto at = [&](std::size_t k) {
            const std::size_t i = 3 * std::size_t(corners[t + k]);
            return glm::dvec3(p[i], p[i + 1], p[i + 2]);
        };
        anyArea = glm::length(glm::cross(at(1) - at(0), at(2) - at(0))) > 0.0;
    }
    if (!anyArea) {
        reader.problems().add(pointer, name + " has no face of non-zero area (its faces are lines or points)");
        return {};
    }
    if (loaded.material) material = *loaded.material;
    if (t_recorded) {
        // The file's bytes were hashed for the scene's digest: a mesh read
        // from the same files before keeps the content digest its arrays had
        // then (MeshDigestMemo.h), instead of their being hashed again.
        const std::string key =
            sha256Hex(name + "\n" + t_recorded->lookupsSince(lookupMark) + "\n" + limitsDigestContext(limits));
        if (std::optional<std::string> remembered = rememberedMeshDigest(key)) {
            loaded.mesh.contentDigest = std::move(*remembered);
        } else {
            loaded.mesh.contentDigest = meshDigest(loaded.mesh);
            rememberMeshDigest(key, loaded.mesh.contentDigest);
        }
    }
    return std::move(loaded.mesh);
}

TriangleMesh readMesh(FieldReader& reader, const Limits& limits, Material& material) {
    if (reader.has("mesh")) return readStoredMesh(reader, material);
    if (reader.has("file")) return readNamedMeshFile(reader, limits, material);
    if (reader.has("gltf") || reader.has("obj")) return readMeshFile(reader, limits, material);
    if (reader.field("mtl")) reader.problems().add(reader.pointerOf("mtl"), "belongs with obj");
    TriangleMesh mesh;
    const std::size_t maxFloats = static_cast<std::size_t>(limits.maxMeshVertices) * 3;
    const std::size_t maxIndices = static_cast<std::size_t>(limits.maxTriangles) * 3;
    if (!reader.has("positions")) reader.problems().add(reader.pointerOf("positions"), "is required");
    bool ok = readNumberArray(reader, "positions", mesh.positions, maxFloats);
    ok = readNumberArray(reader, "normals", mesh.normals, maxFloats) && ok;
    ok = readNumberArray(reader, "indices", mesh.indices, maxIndices) && ok;
    if (!ok) return mesh;

    const std::size_t vertexCount = mesh.positions.size() / 3;
    if (mesh.positions.size() % 3 != 0) {
        reader.problems().add(reader.pointerOf("positions"), "length must be a multiple of 3 (x, y, z)");
    } else if (vertexCount < 3) {
        reader.problems().add(reader.pointerOf("positions"), "must hold at least 3 vertices");
    }
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
        reader.problems().add(reader.pointerOf("normals"), "must have as many elements as positions");
    }
    if (reader.has("indices")) {
        if (mesh.indices.size() % 3 != 0 || mesh.indices.empty()) {
            reader.problems().add(reader.pointerOf("indices"), "length must be a non-zero multiple of 3");
        }
        for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
            if (mesh.indices[i] >= vertexCount) {
                reader.problems().add(reader.pointerOf("indices") + "/" + std::to_string(i),
                                      "must be < the vertex count " + std::to_string(vertexCount));
            }
        }
    } else if (vertexCount % 3 != 0) {
        reader.problems().add(reader.pointerOf("positions"),
                              "without indices, must hold whole triangles (a multiple of 9 numbers)");
    } else {
        mesh.indices.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) mesh.indices[i] = static_cast<std::uint32_t>(i);
    }
    return mesh;
}

std::optional<Object> readObject(FieldReader reader, const Limits& limits) {
    const std::optional<ShapeType> type = reader.choice<ShapeType>("type", kShapeTypeNames);
    if (!reader.has("type")) reader.problems().add(reader.pointerOf("type"), "is required");
    if (!type) return std::nullopt;

    Object object;
    const Range positive = Range::above(0.0);
    switch (*type) {
    case ShapeType::Sphere: {
        Sphere sphere;
        sphere.center = reader.vec3("center", sphere.center);
        sphere.radius = reader.number("radius", sphere.radius, positive);
        object.shape = sphere;
        break;
    }
    case ShapeType::Plane: {
        Plane plane;
        plane.center = reader.vec3("center", plane.center);
        plane.normal = readDirection(reader, "normal", plane.normal);
        plane.size = reader.vec2("size", plane.size, positive);
        object.shape = plane;
        break;
    }
    case ShapeType::Box: {
        Box box;
        box.center = reader.vec3("center", box.center);
        box.size = reader.color("size", box.size, positive);
        object.shape = box;
        break;
    }
    case ShapeType::Cylinder: {
        Cylinder cylinder;
        cylinder.center = reader.vec3("center", cylinder.center);
        cylinder.radius = reader.number("radius", cylinder.radius, positive);
        cylinder.height = reader.number("height", cylinder.height, positive);
        object.shape = cylinder;
        break;
    }
    case ShapeType::Torus: {
        Torus torus;
        torus.center = reader.vec3("center", torus.center);
        torus.majorRadius = reader.number("major_radius", torus.majorRadius, positive);
        torus.minorRadius = reader.number("minor_radius", torus.minorRadius, positive);
        if (torus.minorRadius >= torus.majorRadius) {
            reader.problems().add(reader.pointerOf("minor_radius"), "must be less than major_radius");
        }
        object.shape = torus;
        break;
    }
    case ShapeType::Mesh:
        object.shape = readMesh(reader, limits, object.material);
        break;
    }

    if (const json* material = reader.field("material")) {
        if (material->is_object()) {
            object.material = readMaterial({*material, reader.pointerOf("material"), reader.problems()}, object.material);
            if (auto* mesh = std::get_if<TriangleMesh>(&object.shape)) overrideParts(*material, object.material, mesh->parts);
        }
        else reader.problems().add(reader.pointerOf("material"), "must be an object");
    }
    if (const json* transform = reader.field("transform")) {
        if (transform->is_object()) object.worldFromObject = readTransform({*transform, reader.pointerOf("transform"), reader.problems()});
        else reader.problems().add(reader.pointerOf("transform"), "must be an object");
    }
    object.shading = readObjectShading(reader);
    if (reader.has("tessellation")) object.tessellation = readTessellation(reader, "tessellation", limits, std::nullopt);
    reader.finish();
    return object;
}

void readRender(FieldReader reader, RenderOptions& render, const Limits& limits) {
    render.shading = reader.choice<ShadingMethod>("shading", kShadingMethodNames, ShadingMethod::Auto);
    render.referenceSamples = reader.integer("reference_samples", render.referenceSamples, 1, limits.maxReferenceSamples);
    render.specular = reader.choice<SpecularModel>("specular", kSpecularModelNames, render.specular);
    render.twoSided = reader.boolean("two_sided", render.twoSided);
    render.tessellation = readTessellation(reader, "tessellation", limits, render.tessellation);
    render.maxError = reader.number("max_error", render.maxError, Range::above(0.0));
    render.verify = reader.choice<bool>("verify", kVerifyNames, render.verify);
    reader.finish();
}

// Reads an optional member that must be an object, reporting it if it is not.
template <typename Read>
void readSection(FieldReader& root, const char* key, Read read) {
    const json* section = root.field(key);
    if (!section) return;
    if (!section->is_object()) {
        root.problems().add(root.pointerOf(key), "must be an object");
        return;
    }
    read(FieldReader(*section, root.pointerOf(key), root.problems()));
}

void readScene(const json& document, Scene& scene, const Limits& limits, Problems& problems) {
    if (!document.is_object()) {
        problems.add("", "a scene must be a JSON object");
        return;
    }
    FieldReader root(document, "", problems);
    readSection(root, "image", [&](FieldReader r) { readImage(std::move(r), scene, limits); });
    CameraFitRequest fit;
    readSection(root, "camera", [&](FieldReader r) { readCamera(std::move(r), scene.camera, fit); });
    scene.ambient = root.color("ambient", scene.ambient, kIntensity);

    if (const json* lights = root.field("lights")) {
        scene.lights.clear();
        if (!lights->is_array()) {
            problems.add("/lights", "must be an array");
        } else if (lights->size() > static_cast<std::size_t>(limits.maxLights)) {
            problems.add("/lights", "must have at most " + std::to_string(limits.maxLights) + " lights");
        } else {
            int areaSamples = 0;
            for (std::size_t i = 0; i < lights->size(); ++i) {
                const std::string pointer = "/lights/" + std::to_string(i);
                if (!(*lights)[i].is_object()) {
                    problems.add(pointer, "must be an object");
                } else if (auto light = readLight({(*lights)[i], pointer, problems}, limits)) {
                    scene.lights.push_back(*light);
                    // The area lights' points share one uniform block in the shaders.
                    if (auto area = std::get_if<AreaLight>(&*light)) {
                        // "auto" takes at least one point; the planner keeps it within the rest.
                        areaSamples += area->samples.value_or(1);
                        if (areaSamples > limits.maxAreaSamplesTotal) {
                            problems.add(pointer + "/samples", "the area lights of a scene may use at most " +
                                                                   std::to_string(limits.maxAreaSamplesTotal) +
                                                                   " samples in all");
                        }
                    }
                }
            }
        }
    }

    const json* objects = root.field("objects");
    if (!objects) {
        problems.add("/objects", "is required");
    } else if (!objects->is_array()) {
        problems.add("/objects", "must be an array");
    } else if (objects->size() > static_cast<std::size_t>(limits.maxObjects)) {
        problems.add("/objects", "must have at most " + std::to_string(limits.maxObjects) + " objects");
    } else {
        for (std::size_t i = 0; i < objects->size(); ++i) {
            const std::string pointer = "/objects/" + std::to_string(i);
            if (!(*objects)[i].is_object()) {
                problems.add(pointer, "must be an object");
            } else if (auto object = readObject({(*objects)[i], pointer, problems}, limits)) {
                scene.objects.push_back(std::move(*object));
            }
        }
    }
    readSection(root, "render", [&](FieldReader r) { readRender(std::move(r), scene.render, limits); });
    root.finish();
    if (fit.margin && problems.empty()) {
        fitCamera(scene.camera, sceneBounds(scene.objects), *fit.margin, fit.positionGiven,
                  double(scene.image.width) / double(scene.image.height));
    }
}

}  // namespace

ParseResult parseScene(std::string_view text, const Limits& limits, std::string_view digestContext) {
    return parseScene(text, limits, digestContext, kNoFiles);
}

ParseResult parseScene(std::string_view text, const Limits& limits, std::string_view digestContext,
                       const FileSet& files) {
    ParseResult result;
    CompactParse parsed = parseCompactJson(text, true, limits.maxJsonDepth);
    if (parsed.error) {
        SyntaxError syntax;
        syntax.message = parsed.error->message;
        locate(text, parsed.error->position > 0 ? parsed.error->position - 1 : 0, syntax);
        result.syntax = std::move(syntax);
        return result;
    }
    if (parsed.problem) {
        result.problems.push_back(std::move(*parsed.problem));
        return result;
    }

    Problems problems(limits.maxErrors);
    Scene scene;
    struct DocumentScope {
        explicit DocumentScope(const CompactDocument& d) { t_document = &d; }
        ~DocumentScope() { t_document = nullptr; }
    } scope(*parsed.document);
    const RecordedFileSet recorded(files);
    struct FilesScope {
        explicit FilesScope(const RecordedFileSet& f) {
            t_files = &f;
            t_recorded = &f;
        }
        ~FilesScope() {
            t_files = nullptr;
            t_recorded = nullptr;
        }
    } filesScope(recorded);
    readScene(parsed.document->root, scene, limits, problems);
    if (problems.empty()) {
        // Each mesh's digest, once: the GL mesh cache and the planner's mesh
        // facts are keyed by it (an uploaded mesh comes with its own). The
        // long arrays are hashed once, for the scene's digest and its inline
        // meshes' digests both.
        const std::vector<Sha256Bytes> packed = packedDigests(*parsed.document);
        for (Object& object : scene.objects) {
            auto* mesh = std::get_if<TriangleMesh>(&object.shape);
            if (mesh && mesh->contentDigest.empty()) mesh->contentDigest = meshDigest(*mesh, *parsed.document, packed);
        }
        result.scene = std::move(scene);
        if (!digestContext.empty()) {
            result.digest = sceneDigest(*parsed.document, packed, std::string(digestContext) + recorded.digests());
        }
    } else {
        result.problems = problems.list();
        result.problemsTruncated = problems.truncated();
    }
    return result;
}

}  // namespace phongd
