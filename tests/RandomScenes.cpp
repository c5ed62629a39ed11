#include "RandomScenes.h"

#include "Base64.h"
#include "MeshFileWriters.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

namespace phongd::test {

const std::vector<std::string> kRandomObjectKinds = {
    "sphere",      "box",       "cylinder",  "torus",    "plane",
    "mesh-normals",  // an inline mesh with its exact normals
    "mesh-computed", // an inline mesh whose normals phongd computes
    "mesh-quad",     // a flat two-triangle mesh (a floor, a wall)
    "mesh-glb",      // a .glb in base64
    "mesh-obj",      // OBJ text
};
const std::vector<std::string> kRandomLightKinds = {"point", "directional", "spot", "area-rect", "area-disk"};
const std::vector<double> kRandomBudgets = {0.5 / 255.0, 2.0 / 255.0, 8.0 / 255.0};

namespace {

using Json = nlohmann::ordered_json;
constexpr double kPi = 3.14159265358979323846;

struct Vec {
    double x = 0, y = 0, z = 0;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec normalize(Vec a) { return (1.0 / std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z)) * a; }

// Four decimals: short scene text that reads well in a failure message.
double rounded(double value) { return std::round(value * 1e4) / 1e4; }
Json json(Vec v) { return Json::array({rounded(v.x), rounded(v.y), rounded(v.z)}); }

// The seeded draws, mapped here so that every standard library gives the same scene.
class Draw {
public:
    explicit Draw(std::uint64_t seed) : m_engine(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(m_engine() >> 11) * 0x1.0p-53; }
    int integer(int lo, int hi) { return lo + int(m_engine() % std::uint64_t(hi - lo + 1)); }  // [lo, hi]
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    template <typename T>
    const T& pick(const std::vector<T>& from) { return from[std::size_t(integer(0, int(from.size()) - 1))]; }
    Vec inBox(Vec lo, Vec hi) { return {uniform(lo.x, hi.x), uniform(lo.y, hi.y), uniform(lo.z, hi.z)}; }
    // A direction at an elevation (degrees above the horizon) in [lo, hi], any azimuth.
    Vec above(double loDegrees, double hiDegrees) {
        const double elevation = uniform(loDegrees, hiDegrees) * kPi / 180.0, azimuth = uniform(0.0, 2.0 * kPi);
        return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth)};
    }
    Json colour(double lo, double hi) {
        if (chance(0.3)) return rounded(uniform(lo, hi));  // grey
        return Json::array({rounded(uniform(lo, hi)), rounded(uniform(lo, hi)), rounded(uniform(lo, hi))});
    }

private:
    std::mt19937_64 m_engine;
};

Json randomMaterial(Draw& draw) {
    Json material;
    material["color"] = draw.colour(0.2, 1.0);
    material["ka"] = rounded(draw.uniform(0.0, 0.3));
    material["kd"] = rounded(draw.uniform(0.2, 0.9));
    material["ks"] = draw.chance(0.3) ? 0.0 : rounded(draw.uniform(0.1, 0.8));
    material["shininess"] = draw.pick(std::vector<double>{1, 5, 10, 20, 40, 80, 150});
    if (draw.chance(0.2)) material["specular_color"] = draw.colour(0.5, 1.0);
    return material;
}

Json meshArrays(const MeshGeometry& geometry, bool withNormals) {
    Json object = {{"type", "mesh"}};
    Json positions = Json::array(), normals = Json::array();
    for (float p : geometry.positions) positions.push_back(rounded(p));
    for (float n : geometry.normals) normals.push_back(n);  // exact: they are the surface's
    object["positions"] = positions;
    if (withNormals && !geometry.normals.empty()) object["normals"] = normals;
    object["indices"] = geometry.indices;
    return object;
}

// A square of side `side` in y = 0, its front up (+y): two triangles.
MeshGeometry quad(double side) {
    const float h = float(side / 2.0);
    MeshGeometry geometry;
    geometry.positions = {-h, 0, -h, -h, 0, h, h, 0, h, h, 0, -h};
    geometry.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
    geometry.indices = {0, 1, 2, 0, 2, 3};
    return geometry;
}

// A wavy sheet y = a·sin(k x)·cos(k z) over [-1, 1]², front up: a surface with
// no exact normals to send, so phongd computes them.
MeshGeometry wavySheet(int cells, double amplitude, double frequency) {
    MeshGeometry geometry;
    for (int i = 0; i <= cells; ++i) {
        for (int j = 0; j <= cells; ++j) {
            const double x = -1.0 + 2.0 * i / cells, z = -1.0 + 2.0 * j / cells;
            geometry.positions.insert(geometry.positions.end(),
                                      {float(x), float(amplitude * std::sin(frequency * x) * std::cos(frequency * z)),
                                       float(z)});
        }
    }
    for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
            const std::uint32_t a = std::uint32_t(i * (cells + 1) + j), c = a + 1;  // c: +z
            const std::uint32_t b = a + std::uint32_t(cells + 1), d = b + 1;          // b: +x
            geometry.indices.insert(geometry.indices.end(), {a, c, d, a, d, b});
        }
    }
    return geometry;
}

// A placement about the world origin (DESIGN: rotation acts about the origin,
// so the shape is made there and translated).
Json placed(Vec at, Draw& draw, bool rotate, Json scale = nullptr) {
    Json transform = {{"translate", json(at)}};
    if (rotate) transform["rotate"] = json(draw.inBox({-90, -90, -90}, {90, 90, 90}));
    if (!scale.is_null()) transform["scale"] = scale;
    return transform;
}

Json randomObject(const std::string& kind, Draw& draw) {
    // Objects about the origin, a floor below them.
    const Vec at = draw.inBox({-0.8, -0.5, -0.8}, {0.8, 0.6, 0.8});
    const double size = draw.uniform(0.4, 1.0);
    Json object;
    if (kind == "sphere") {
        object = {{"type", "sphere"}, {"center", json(at)}, {"radius", rounded(size)}};
    } else if (kind == "box") {
        object = {{"type", "box"}, {"size", json(draw.inBox({0.6 * size, 0.6 * size, 0.6 * size}, {1.6 * size, 1.6 * size, 1.6 * size}))}};
        object["transform"] = placed(at, draw, true);
    } else if (kind == "cylinder") {
        object = {{"type", "cylinder"}, {"radius", rounded(size * draw.uniform(0.3, 0.8))},
                  {"height", rounded(size * draw.uniform(0.8, 2.0))}};
        object["transform"] = placed(at, draw, draw.chance(0.7));
    } else if (kind == "torus") {
        object = {{"type", "torus"}, {"major_radius", rounded(size)},
                  {"minor_radius", rounded(size * draw.uniform(0.15, 0.45))}};
        object["transform"] = placed(at, draw, draw.chance(0.7));
    } else if (kind == "plane") {
        const Vec normal = draw.chance(0.7) ? Vec{0, 1, 0} : draw.above(50, 90);
        object = {{"type", "plane"}, {"center", json(Vec{draw.uniform(-0.5, 0.5), draw.uniform(-1.3, -0.8), draw.uniform(-0.5, 0.5)})},
                  {"normal", json(normal)}};
        if (draw.chance(0.5)) object["size"] = rounded(draw.uniform(2.0, 4.0));
        else object["size"] = Json::array({rounded(draw.uniform(2.0, 4.0)), rounded(draw.uniform(2.0, 4.0))});
    } else if (kind == "mesh-normals") {
        object = meshArrays(uvSphere(draw.integer(3, 12), float(size)), true);
        Json scale = draw.chance(0.3) ? json(draw.inBox({0.6, 0.6, 0.6}, {1.4, 1.4, 1.4})) : Json(nullptr);
        object["transform"] = placed(at, draw, !scale.is_null(), scale);
    } else if (kind == "mesh-computed") {
        if (draw.chance(0.5)) {
            object = meshArrays(uvSphere(draw.integer(3, 12), float(size)), false);
            object["transform"] = placed(at, draw, false);
        } else {
            object = meshArrays(wavySheet(draw.integer(3, 12), draw.uniform(0.05, 0.4), draw.uniform(1.0, 4.0)), false);
            object["transform"] = placed(at, draw, draw.chance(0.5), rounded(size * 1.5));
        }
    } else if (kind == "mesh-quad") {
        object = meshArrays(quad(draw.uniform(2.0, 4.0)), draw.chance(0.5));
        // A floor, or now and then a tilted one.
        object["transform"] = placed(Vec{draw.uniform(-0.5, 0.5), draw.uniform(-1.3, -0.8), draw.uniform(-0.5, 0.5)},
                                     draw, false);
        if (draw.chance(0.3)) object["transform"]["rotate"] = json(draw.inBox({-30, 0, -30}, {30, 0, 30}));
    } else if (kind == "mesh-glb" || kind == "mesh-obj") {
        MeshGeometry geometry = draw.chance(0.6) ? uvSphere(draw.integer(4, 10), 1.0f) : unitCube();
        if (draw.chance(0.4)) geometry.normals.clear();
        object = {{"type", "mesh"}};
        if (kind == "mesh-glb") object["gltf"] = encodeBase64(glbOf(gltfModel(geometry)));
        else object["obj"] = objOf(geometry);
        object["transform"] = placed(at, draw, draw.chance(0.5), rounded(size));
    }
    object["material"] = randomMaterial(draw);
    return object;
}

Json attenuation(Draw& draw) {
    if (draw.chance(0.5)) return Json::array({1, 0, 0});
    return Json::array({1, rounded(draw.uniform(0.0, 0.3)), rounded(draw.uniform(0.0, 0.1))});
}

Json randomLight(const std::string& kind, Draw& draw) {
    Json light;
    const Vec aim = draw.inBox({-0.7, -0.7, -0.7}, {0.7, 0.3, 0.7});  // where a spot or an area light faces
    if (kind == "point") {
        light = {{"type", "point"}, {"position", json(draw.uniform(1.8, 5.0) * draw.above(15, 80))}};
        light["attenuation"] = attenuation(draw);
    } else if (kind == "directional") {
        light = {{"type", "directional"}, {"direction", json(-1.0 * draw.above(20, 85))}};
    } else if (kind == "spot") {
        const Vec position = draw.uniform(1.8, 5.0) * draw.above(30, 85);
        light = {{"type", "spot"}, {"position", json(position)}, {"direction", json(aim - position)},
                 {"cutoff", rounded(draw.uniform(8.0, 45.0))}, {"exponent", rounded(draw.pick(std::vector<double>{0, 2, 10, 40}) * draw.uniform(0.5, 1.0))}};
        light["attenuation"] = attenuation(draw);
    } else {
        const Vec centre = draw.uniform(1.5, 4.0) * draw.above(30, 85);
        const Vec normal = normalize(aim - centre);
        if (kind == "area-rect") {
            // u × v must face the objects: e1 ⟂ n, e2 = n × e1, so e1 × e2 = n.
            const Vec e1 = normalize(cross(normal, draw.inBox({-1, -1, -1}, {1, 1, 1}) + Vec{0.01, 0.02, 0.03}));
            const Vec e2 = cross(normal, e1);
            light = {{"type", "area"}, {"shape", "rect"}, {"center", json(centre)},
                     {"u", json(draw.uniform(0.2, 1.5) * e1)}, {"v", json(draw.uniform(0.2, 1.5) * e2)}};
        } else {
            light = {{"type", "area"}, {"shape", "disk"}, {"center", json(centre)}, {"normal", json(normal)},
                     {"radius", rounded(draw.uniform(0.1, 0.8))}};
        }
        light["attenuation"] = attenuation(draw);
    }
    light["intensity"] = draw.colour(0.4, 1.0);
    return light;
}

Json randomCamera(Draw& draw) {
    const Vec target = draw.inBox({-0.3, -0.4, -0.3}, {0.3, 0.2, 0.3});
    Json camera = {{"position", json(target + draw.uniform(2.5, 4.5) * draw.above(5, 60))}, {"target", json(target)}};
    const bool orthographic = draw.chance(0.15);
    if (orthographic) camera["projection"] = "orthographic";
    else camera["fov_y"] = rounded(draw.uniform(35.0, 50.0));
    // Mostly framed by phongd ("fit": the direction drawn, the distance from
    // the objects' bounds), so that small objects fill a small image; now and
    // then placed as drawn, the objects wherever they fall.
    if (draw.chance(0.5)) camera["fit"] = rounded(draw.uniform(0.0, 0.3));
    else if (orthographic) camera["height"] = rounded(draw.uniform(2.5, 4.0));
    return camera;
}

Json imageOf(const RandomSceneOptions& options) {
    return {{"width", options.width}, {"height", options.height}};
}

Json allOnAuto(double budget) {
    return {{"shading", "auto"}, {"tessellation", "auto"}, {"max_error", budget}};
}

// One spot straight down onto y = 0, its cone (radius 0.73 there) far inside
// a 4 × 4 floor: no vertex of a two-triangle quad lies in it.
std::string spotOverFloor(const Json& floor, const RandomSceneOptions& options) {
    Json scene;
    scene["image"] = imageOf(options);
    scene["camera"] = {{"position", {0, 3, 4}}, {"target", {0, 0, 0}}, {"fov_y", 45}};
    scene["ambient"] = 0.2;
    scene["lights"] = Json::array({{{"type", "spot"}, {"position", {0, 2, 0}}, {"direction", {0, -1, 0}},
                                    {"cutoff", 20}, {"exponent", 5}, {"intensity", 1.0}}});
    Json object = floor;
    object["material"] = {{"color", 0.9}, {"ka", 0.1}, {"kd", 0.8}, {"ks", 0.3}, {"shininess", 20}};
    scene["objects"] = Json::array({object});
    scene["render"] = allOnAuto(0.5 / 255.0);
    return scene.dump();
}

}  // namespace

std::string RandomScene::summary() const {
    std::string text = "seed " + std::to_string(seed) + ": ";
    for (std::size_t i = 0; i < objectKinds.size(); ++i) text += (i ? "," : "") + objectKinds[i];
    text += " |";
    for (std::size_t i = 0; i < lightKinds.size(); ++i) text += (i ? "," : " ") + lightKinds[i];
    char budgetText[32];
    std::snprintf(budgetText, sizeof budgetText, " | %g/255", budget * 255.0);
    return text + budgetText;
}

RandomScene randomScene(std::uint64_t seed, const RandomSceneOptions& options) {
    Draw draw(seed);
    RandomScene result;
    result.seed = seed;
    result.budget = draw.pick(kRandomBudgets);
    const std::size_t objects = kRandomObjectKinds.size();
    result.objectKinds.push_back(kRandomObjectKinds[seed % objects]);
    for (int i = draw.integer(0, 2); i > 0; --i) result.objectKinds.push_back(draw.pick(kRandomObjectKinds));
    result.lightKinds.push_back(kRandomLightKinds[(seed / objects) % kRandomLightKinds.size()]);
    if (draw.chance(0.4)) result.lightKinds.push_back(draw.pick(kRandomLightKinds));

    Json scene;
    scene["image"] = imageOf(options);
    scene["camera"] = randomCamera(draw);
    scene["ambient"] = draw.colour(0.0, 0.5);
    scene["lights"] = Json::array();
    for (const std::string& kind : result.lightKinds) scene["lights"].push_back(randomLight(kind, draw));
    scene["objects"] = Json::array();
    for (const std::string& kind : result.objectKinds) scene["objects"].push_back(randomObject(kind, draw));
    scene["render"] = allOnAuto(result.budget);
    result.json = scene.dump();
    return result;
}

std::string spotOverMeshQuadScene(const RandomSceneOptions& options) {
    Json floor = meshArrays(quad(4.0), true);
    return spotOverFloor(floor, options);
}

std::string spotOverPlaneScene(const RandomSceneOptions& options) {
    return spotOverFloor({{"type", "plane"}, {"center", {0, 0, 0}}, {"normal", {0, 1, 0}}, {"size", 4}}, options);
}

}  // namespace phongd::test
