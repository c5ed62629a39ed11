// Programs specialised to the scene, and back faces culled, change no pixel:
// every golden scene, and scenes made to trip culling up (a camera inside a
// closed object, the near plane cutting one, a mirrored transform, a mesh
// wound inward), drawn by each method with the specialised programs and with
// the general program (nothing culled), must agree.
#include "FaceCulling.h"
#include "GLTestSupport.h"
#include "Tessellation.h"
#include "ImageCompare.h"
#include "ReferenceRenderer.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#ifndef PHONGD_GOLDEN_DIR
#error "PHONGD_GOLDEN_DIR must name tests/golden"
#endif

namespace phongd {
namespace {

using test::generalRendererFor;
using test::rendererFor;
using test::sceneFrom;

// One 8-bit step. Both programs evaluate the same equation in float; what
// differs is the order of the sum over lights (grouped by type) and the
// folding of constants, a few ulps, far below a step. Culling changes no
// covered pixel at all.
constexpr double kAgreement = 1.0 / 255.0;

// A frame that is mostly background would agree trivially.
double litShare(const Image& image) {
    std::size_t lit = 0;
    for (std::size_t i = 0; i < image.floats.size(); i += 4) {
        if (image.floats[i] + image.floats[i + 1] + image.floats[i + 2] > 0.05f) ++lit;
    }
    return double(lit) / double(image.floats.size() / 4);
}

// Pixels next to the background in `image`: the silhouette. Where a closed
// surface's front and back faces meet there, their depths tie within float
// rounding, and without culling the back face can win the pixel; culling
// removes that wrong winner, so these pixels may rightly differ.
std::vector<bool> silhouetteOf(const Image& image, const Color& background) {
    const int w = image.width, h = image.height;
    auto isBackground = [&](int x, int y) {
        const float* p = &image.floats[(std::size_t(y) * w + x) * 4];
        return p[0] == float(background.r) && p[1] == float(background.g) && p[2] == float(background.b);
    };
    std::vector<bool> mask(std::size_t(w) * h, false);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = std::clamp(x + dx, 0, w - 1), ny = std::clamp(y + dy, 0, h - 1);
                    if (isBackground(nx, ny) && !isBackground(x, y)) mask[std::size_t(y) * w + x] = true;
                }
            }
        }
    }
    return mask;
}

// `silhouettes` false: leave the silhouette out (see silhouetteOf); the golden
// scenes are compared on every pixel.
void expectSpecialisedMatchesGeneral(Scene scene, Backend backend, const std::string& what,
                                     bool silhouettes = true) {
    // Where one object is seen against another the two meet at a silhouette
    // too, and at a coarse level a culled back face may have won it: the
    // reference's object boundaries (rows top-down) are left out as well.
    std::vector<bool> objectEdges;
    if (!silhouettes) {
        const ReferenceFrame reference = renderReference(scene);
        objectEdges = reference.silhouetteMask();
    }
    for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
        scene.render.shading = method;
        const Image specialised = rendererFor(backend).render(scene, Readback::Float);
        const Image general = generalRendererFor(backend).render(scene, Readback::Float);
        EXPECT_GT(litShare(general), 0.02) << what << ": the general frame is almost empty";
        // compareImages takes its mask rows top-down; silhouetteOf's follow the
        // image's, bottom-up.
        const std::vector<bool> background = silhouetteOf(general, scene.image.background);
        const int w = general.width, h = general.height;
        std::vector<bool> mask(background.size(), false);
        for (int row = 0; row < h; ++row) {
            for (int x = 0; x < w; ++x) {
                const std::size_t top = std::size_t(row) * w + x, bottom = std::size_t(h - 1 - row) * w + x;
                mask[top] = background[bottom] || (!objectEdges.empty() && objectEdges[top]);
            }
        }
        const CompareMetrics difference = compareImages(specialised, general, silhouettes ? nullptr : &mask);
        EXPECT_LE(difference.maxError, kAgreement)
            << what << ", " << toString(method) << ": worst at (" << difference.worstX << ", "
            << difference.worstRow << ")";
    }
}

std::vector<std::string> goldenScenes() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(PHONGD_GOLDEN_DIR)) {
        if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string readGolden(const std::string& name) {
    std::ifstream file(std::string(PHONGD_GOLDEN_DIR) + "/" + name + ".json");
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

using ProgramParam = std::tuple<std::string, Backend>;

class SpecialisedGoldenGLTest : public testing::TestWithParam<ProgramParam> {};

// At the silhouette's level of each object, as these scenes were drawn before
// the error budget: at the finer levels it may choose, triangles get smaller
// than a pixel, and the general program (nothing culled) lets a back face win
// a single interior pixel now and then (disk_over_sphere at level 160: one
// pixel 0.99 brighter, lit from inside). Not drawing those faces is what
// culling is for; the programs themselves are what this test compares.
TEST_P(SpecialisedGoldenGLTest, MatchesTheGeneralProgram) {
    const auto& [name, backend] = GetParam();
    Scene scene = sceneFrom(readGolden(name));
    for (Object& object : scene.objects) {
        if (!object.tessellation) {
            object.tessellation = autoTessellationLevel(object, scene.camera, scene.image.height,
                                                        Limits{}.maxTessellationLevel);
        }
    }
    expectSpecialisedMatchesGeneral(scene, backend, name);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, SpecialisedGoldenGLTest,
                         testing::Combine(testing::ValuesIn(goldenScenes()),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<ProgramParam>& p) {
                             return std::get<0>(p.param) + "_" + toString(std::get<1>(p.param));
                         });

// Scenes where culling the back faces would be wrong, or where the variant
// key matters: each must still match the general program.
const std::pair<const char*, const char*> kTrickyScenes[] = {
    {"camera_inside_sphere",
     R"({"image": {"width": 96, "height": 96}, "camera": {"position": [0.2, 0.1, 0.3], "target": [0, 0, -1]},
         "lights": [{"type": "point", "position": [0, 0.5, 0]}],
         "objects": [{"type": "sphere", "radius": 2, "material": {"color": [0.9, 0.7, 0.5]}}]})"},
    {"near_plane_cuts_box",
     R"({"image": {"width": 96, "height": 96}, "camera": {"position": [0, 0, 1.2], "target": [0, 0, 0], "near": 0.9},
         "lights": [{"type": "point", "position": [0.3, 0.4, 0.2]}],
         "objects": [{"type": "box", "size": 1.2, "material": {"color": [0.6, 0.8, 0.9]}}]})"},
    {"mirrored_torus",
     R"({"image": {"width": 96, "height": 96}, "camera": {"position": [0, 2, 3], "target": [0, 0, 0]},
         "lights": [{"type": "point", "position": [2, 3, 1]}],
         "objects": [{"type": "torus", "transform": {"scale": [-1, 1, 1]}, "material": {"color": [0.8, 0.5, 0.9]}}]})"},
    {"mesh_wound_inward",
     R"({"image": {"width": 96, "height": 96}, "camera": {"position": [1.5, 1.2, 2.5], "target": [0, 0, 0]},
         "lights": [{"type": "point", "position": [2, 3, 2]}],
         "objects": [{"type": "mesh",
                      "positions": [1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1],
                      "indices": [0, 4, 2, 2, 4, 1, 1, 4, 3, 3, 4, 0, 2, 5, 0, 1, 5, 2, 3, 5, 1, 0, 5, 3],
                      "material": {"color": [0.4, 0.8, 0.4], "ks": 0.3}}]})"},
    {"every_light_type_and_matte",
     R"({"image": {"width": 96, "height": 96}, "camera": {"position": [0, 2, 4], "target": [0, 0, 0]},
         "ambient": 0.5,
         "lights": [{"type": "area", "center": [0, 3, 0], "samples": 4},
                    {"type": "spot", "position": [1, 2, 1], "direction": [-1, -2, -1], "cutoff": 25},
                    {"type": "directional", "direction": [1, -1, -1], "intensity": 0.4},
                    {"type": "point", "position": [-2, 2, 2], "intensity": 0.6, "attenuation": [1, 0.1, 0.02]}],
         "objects": [{"type": "plane", "size": 6, "material": {"ks": 0}},
                     {"type": "sphere", "center": [0, 0.6, 0], "radius": 0.6, "material": {"ks": 0.8, "shininess": 50}},
                     {"type": "cylinder", "center": [1.2, 0.5, 0], "material": {"specular_color": 0}}]})"},
    {"orthographic_one_sided",
     R"({"image": {"width": 96, "height": 96}, "camera": {"projection": "orthographic", "position": [0, 0, 3]},
         "lights": [{"type": "directional", "direction": [-1, -1, -2]}],
         "objects": [{"type": "cylinder", "transform": {"rotate": [30, 20, 0]}}],
         "render": {"two_sided": false, "specular": "blinn"}})"},
};

class SpecialisedTrickyGLTest : public testing::TestWithParam<Backend> {};

TEST_P(SpecialisedTrickyGLTest, MatchesTheGeneralProgram) {
    for (const auto& [name, json] : kTrickyScenes) {
        expectSpecialisedMatchesGeneral(sceneFrom(json), GetParam(), name, /*silhouettes=*/false);
    }
}

// A renderer made for one frame compiles what that frame needs and no more.
TEST_P(SpecialisedTrickyGLTest, CompilesOnlyWhatTheSceneNeeds) {
    ContextOptions options;
    options.backend = GetParam();
    GLRendererOptions rendererOptions;
    rendererOptions.warmUp = false;
    GLRenderer renderer(options, Limits{}, rendererOptions);
    EXPECT_EQ(renderer.cachedProgramCount(), 0u);
    Scene scene = sceneFrom(kTrickyScenes[4].second);
    renderer.render(scene);
    // Phong for all three objects: the open plane (two-sided, matte), the
    // sphere (culled, specular) and the cylinder (culled, Os = 0: no specular).
    EXPECT_EQ(renderer.cachedProgramCount(), 3u);
    renderer.render(scene);
    EXPECT_EQ(renderer.cachedProgramCount(), 3u);
}

INSTANTIATE_TEST_SUITE_P(Backends, SpecialisedTrickyGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

// Which faces are hidden, decided without GL.
TEST(FaceCullingTest, ClosedShapesSeenFromOutsideHideTheirBackFaces) {
    const Scene scene = sceneFrom(R"({"objects": [{"type": "sphere"}, {"type": "plane"}]})");
    const ViewTransform view = makeViewTransform(scene.camera, 64, 64);
    auto hidden = [&](const Object& object) {
        return hiddenFaces(object, MeshClosure::Open, worldBoundingSphere(object), view, scene.camera);
    };
    EXPECT_EQ(hidden(scene.objects[0]), HiddenFaces::Back);
    EXPECT_EQ(hidden(scene.objects[1]), HiddenFaces::None);  // a plane is open
}

TEST(FaceCullingTest, NothingIsHiddenWhenTheNearPlaneMayCutTheObject) {
    Scene scene = sceneFrom(R"({"camera": {"position": [0, 0, 1.5], "near": 0.6}, "objects": [{"type": "sphere"}]})");
    const ViewTransform view = makeViewTransform(scene.camera, 64, 64);
    const Object& sphere = scene.objects[0];
    EXPECT_EQ(hiddenFaces(sphere, MeshClosure::Open, worldBoundingSphere(sphere), view, scene.camera),
              HiddenFaces::None);
    scene.camera.nearPlane = 0.4;  // the sphere's nearest point is 0.5 away
    EXPECT_EQ(hiddenFaces(sphere, MeshClosure::Open, worldBoundingSphere(sphere), view, scene.camera),
              HiddenFaces::Back);
}

MeshData tetrahedron(bool outward) {
    MeshData mesh;
    mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    mesh.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    if (!outward) {
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    }
    return mesh;
}

TEST(FaceCullingTest, MeshClosureFollowsEdgesAndWinding) {
    EXPECT_EQ(meshClosure(tetrahedron(true)), MeshClosure::ClosedOutward);
    EXPECT_EQ(meshClosure(tetrahedron(false)), MeshClosure::ClosedInward);

    MeshData open = tetrahedron(true);
    open.indices.resize(9);  // one face missing
    EXPECT_EQ(meshClosure(open), MeshClosure::Open);

    MeshData inconsistent = tetrahedron(true);
    std::swap(inconsistent.indices[1], inconsistent.indices[2]);  // one face flipped
    EXPECT_EQ(meshClosure(inconsistent), MeshClosure::Open);

    MeshData sheet;  // one triangle, both ways: closed edges, no volume
    sheet.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    sheet.indices = {0, 1, 2, 0, 2, 1};
    EXPECT_EQ(meshClosure(sheet), MeshClosure::Open);
}

}  // namespace
}  // namespace phongd
