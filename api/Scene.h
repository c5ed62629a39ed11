#pragma once
// The scene model: plain data, filled by SceneParser, read by the renderers.
// Every default here is the default of docs/design.md §3. No GL, no HTTP, no JSON.
#include <glm/glm.hpp>

#include "Texture.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace phongd {

using Color = glm::dvec3;  // a colour or an intensity, per channel, linear

enum class ImageFormat { Png, Png16, Exr };
enum class Encoding { Linear, Srgb };
enum class Projection { Perspective, Orthographic };
// Reference: the exact ray caster, for the whole scene (render.shading only).
// Auto: the planner picks flat, Gouraud or Phong per object, the cheapest
// that keeps the object within render.max_error (plan/Planner.h).
enum class ShadingMethod { Flat, Gouraud, Phong, Reference, Auto };
enum class SpecularModel { Phong, Blinn };

struct ImageOptions {
    int width = 512;
    int height = 512;
    Color background{0.0};
    int samples = 1;  // MSAA samples per pixel: 1, 2, 4 or 8
    ImageFormat format = ImageFormat::Png;
    bool formatGiven = false;  // the scene named its format (else `phongd render` takes it from -o's name)
    Encoding encoding = Encoding::Linear;
};

struct Camera {
    Projection projection = Projection::Perspective;
    glm::dvec3 position{0.0, 0.0, 3.0};
    glm::dvec3 target{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fovY = 45.0;   // degrees, full vertical field of view (perspective)
    double height = 2.0;  // world units, full height of the view volume (orthographic)
    double nearPlane = 0.1;
    double farPlane = 100.0;
};

// Hearn–Baker radial attenuation f_rad(d) = min(1, 1 / (a0 + a1·d + a2·d²)).
struct Attenuation {
    double constant = 1.0;   // a0
    double linear = 0.0;     // a1
    double quadratic = 0.0;  // a2
};

struct PointLight {
    glm::dvec3 position{2.0, 2.0, 2.0};
    Color intensity{1.0};
    Attenuation attenuation;
};

struct DirectionalLight {
    glm::dvec3 direction{-1.0, -1.0, -1.0};  // the way the light travels; L = −direction
    Color intensity{1.0};
};

// Warn's spot light: a point light whose f_ang is 0 outside the cone of half
// angle `cutoff` about `direction`, (cos α)^exponent inside.
struct SpotLight {
    glm::dvec3 position{2.0, 2.0, 2.0};
    glm::dvec3 direction{-1.0, -1.0, -1.0};  // the cone's axis, from the light
    double cutoff = 30.0;                    // degrees, (0, 90]
    double exponent = 10.0;                  // e ≥ 0
    Color intensity{1.0};
    Attenuation attenuation;
};

// A distributed light: the limit of points spread uniformly over a rectangle
// (corners center ± u/2 ± v/2, emitting toward u × v) or a disk (emitting
// toward normal), each of intensity Il/M, attenuated by f_rad(d) and weighted
// by the emitter's cosine. The GL path uses `samples` of those points;
// "auto" (nullopt) lets the planner pick how many from render.max_error.
struct AreaLight {
    enum class Shape { Rect, Disk };
    Shape shape = Shape::Rect;
    glm::dvec3 center{0.0, 2.0, 0.0};
    glm::dvec3 u{1.0, 0.0, 0.0};         // rect
    glm::dvec3 v{0.0, 0.0, 1.0};         // rect: u × v = −y, facing down
    glm::dvec3 normal{0.0, -1.0, 0.0};   // disk
    double radius = 0.5;                 // disk
    Color intensity{1.0};
    Attenuation attenuation;
    std::optional<int> samples;  // nullopt: "auto"
};

using Light = std::variant<PointLight, DirectionalLight, SpotLight, AreaLight>;

struct Material {
    Color color{1.0};          // Od
    double ka = 0.1;           // ambient reflection coefficient
    double kd = 0.7;           // diffuse reflection coefficient
    double ks = 0.5;           // specular reflection coefficient
    double shininess = 32.0;   // n
    Color specularColor{1.0};  // Os
    // Od is color × the texel at the surface point where set (Texture.h);
    // shared, as one texture may serve many parts and every copy of a scene.
    std::shared_ptr<const Texture> colorTexture;
};

// Tessellation level: "auto" (nullopt) or a forced level ≥ 1.
using TessellationLevel = std::optional<int>;

// Primitives in their own frame; Object::worldFromObject places them.
struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};
struct Plane {  // a finite rectangle through center, facing normal
    glm::dvec3 center{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};
    glm::dvec2 size{10.0, 10.0};
};
struct Box {
    glm::dvec3 center{0.0};
    glm::dvec3 size{1.0};
};
struct Cylinder {  // axis along +y, capped at both ends
    glm::dvec3 center{0.0};
    double radius = 0.5;
    double height = 1.0;
};
struct Torus {  // axis along +y
    glm::dvec3 center{0.0};
    double majorRadius = 1.0;
    double minorRadius = 0.25;
};
// A run of a mesh's triangles drawn in one material: a glTF primitive, an OBJ
// usemtl group. Its material is final: the scene's overrides are applied.
struct MeshPart {
    std::size_t firstTriangle = 0;
    std::size_t triangleCount = 0;
    Material material;
};

struct TriangleMesh {
    std::vector<float> positions;  // x, y, z per vertex
    std::vector<float> normals;    // empty: area-weighted averages are computed
    std::vector<std::uint32_t> indices;  // three per triangle
    // u, v per vertex, in glTF's convention (v = 0 at a texture's first row);
    // empty where the mesh has none.
    std::vector<float> texcoords{};
    // Empty: the whole mesh is one part, in the object's material. Else they
    // follow each other in triangle order and cover every triangle once.
    std::vector<MeshPart> parts{};
    // meshDigest(*this) (SceneDigest.h) where it is known already: an uploaded
    // mesh's, computed once at its upload (MeshStore.h). Empty: computed where needed.
    std::string contentDigest{};
};

using Shape = std::variant<Sphere, Plane, Box, Cylinder, Torus, TriangleMesh>;

struct Object {
    Shape shape;
    glm::dmat4 worldFromObject{1.0};
    Material material;
    std::optional<ShadingMethod> shading;  // overrides RenderOptions::shading
    std::optional<TessellationLevel> tessellation;  // overrides RenderOptions::tessellation
};

struct RenderOptions {
    ShadingMethod shading = ShadingMethod::Auto;
    SpecularModel specular = SpecularModel::Phong;
    bool twoSided = true;
    TessellationLevel tessellation;  // auto
    double maxError = 0.5 / 255.0;   // intensity units: the interior max error the planner aims at
    int referenceSamples = 1;        // N: the reference renderer's N×N rays per pixel
    bool verify = false;  // "verify": "full": measured against the reference, escalated until met (VerifiedRender.h)
};

struct Scene {
    ImageOptions image;
    Camera camera;
    Color ambient{1.0};  // Ia
    std::vector<Light> lights{PointLight{}};
    std::vector<Object> objects;
    RenderOptions render;
};

}  // namespace phongd
