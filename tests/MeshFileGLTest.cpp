// Meshes read from glTF and OBJ files render on both GL backends and on the
// reference, within the bounds of an inline mesh; a glTF node's transform
// places the mesh as the scene's own transform would; and an OBJ mesh without
// normals draws flat faces across hard edges and the very pixels of the same
// inline mesh across soft ones.
#include "GLTestSupport.h"
#include "ImageCompare.h"
#include "MeshFileWriters.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

enum class FileKind { Glb, Gltf, Obj };

const char* toString(FileKind kind) {
    switch (kind) {
    case FileKind::Glb: return "glb";
    case FileKind::Gltf: return "gltf";
    default: return "obj";
    }
}

// The mesh's field of a scene object: "gltf": base64 or "obj": text.
std::string meshField(FileKind kind, const test::MeshGeometry& geometry, tinygltf::Node node = {}) {
    switch (kind) {
    case FileKind::Glb: return "\"gltf\": \"" + encodeBase64(test::glbOf(test::gltfModel(geometry, node))) + "\"";
    case FileKind::Gltf: return "\"gltf\": \"" + encodeBase64(test::gltfTextOf(test::gltfModel(geometry, node))) + "\"";
    default: return "\"obj\": " + test::jsonString(test::objOf(geometry));
    }
}

std::string inlineFields(const test::MeshGeometry& geometry) {
    auto join = [](const auto& values) {
        std::ostringstream out;
        out.precision(9);
        for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
        return out.str();
    };
    std::string fields = "\"positions\": [" + join(geometry.positions) + "], \"indices\": [" + join(geometry.indices) + "]";
    if (!geometry.normals.empty()) fields += ", \"normals\": [" + join(geometry.normals) + "]";
    return fields;
}

std::string sceneWith(const std::string& meshFields, const std::string& objectExtra = "") {
    return R"({"image": {"width": 128, "height": 128},
        "camera": {"position": [1.2, 1.5, 3.0], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [2, 3, 2]}],
        "objects": [{"type": "mesh", )" + meshFields + objectExtra +
           R"(, "material": {"color": [0.8, 0.5, 0.3], "ks": 0.3, "shininess": 16}}],
        "render": {"shading": "phong"}})";
}

using FileParam = std::tuple<FileKind, Backend>;

class MeshFileGLTest : public testing::TestWithParam<FileParam> {};

// The UV sphere's vertex normals are the whole geometry: the reference
// interpolates the same normals barycentrically, so Phong shading matches it
// within the golden inline mesh's bounds (tests/GoldenGLTest.cpp): 1/255 at
// most over the interior, 0.1/255 on average.
TEST_P(MeshFileGLTest, RendersWithinTheInlineMeshBoundsOfTheReference) {
    const auto [kind, backend] = GetParam();
    const Scene scene = sceneFrom(sceneWith(meshField(kind, test::uvSphere(16))));
    ASSERT_EQ(std::get<TriangleMesh>(scene.objects[0].shape).indices.size(), 16u * 32u * 6u);
    const Comparison comparison = compareWithReference(rendererFor(backend), scene);
    ASSERT_GT(comparison.interior.pixels, 2000) << "the sphere should fill much of the frame";
    EXPECT_LE(comparison.interior.maxError, 1.0 / 255.0)
        << "worst at (" << comparison.interior.worstX << ", " << comparison.interior.worstRow << ")";
    EXPECT_LE(comparison.interior.meanError, 0.1 / 255.0);
    // Not black: the lit side is well above the ambient term.
    float brightest = 0.0f;
    for (std::size_t i = 0; i < comparison.methodImage.floats.size(); i += 4) {
        brightest = std::max(brightest, comparison.methodImage.floats[i]);
    }
    EXPECT_GT(brightest, 0.5f);
    std::cout << "[ figures  ] " << toString(kind) << " on " << phongd::toString(backend) << ": interior max "
              << comparison.interior.maxError * 255.0 << "/255, mean " << comparison.interior.meanError * 255.0
              << "/255 over " << comparison.interior.pixels << " pixels\n";
}

INSTANTIATE_TEST_SUITE_P(Files, MeshFileGLTest,
                         testing::Combine(testing::Values(FileKind::Glb, FileKind::Gltf, FileKind::Obj),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<FileParam>& p) {
                             return std::string(toString(std::get<0>(p.param))) + "_" +
                                    phongd::toString(std::get<1>(p.param));
                         });

class MeshFilePlacementGLTest : public testing::TestWithParam<Backend> {};

double largestDifference(const Image& a, const Image& b) {
    double largest = 0.0;
    for (std::size_t i = 0; i < a.floats.size(); ++i) {
        largest = std::max(largest, std::fabs(double(a.floats[i]) - double(b.floats[i])));
    }
    return largest;
}

// A node that turns the cube 30° about y and moves it draws what the inline
// cube draws under the same scene transform; without the node's transform, the
// picture is a different one.
TEST_P(MeshFilePlacementGLTest, TheNodeTransformPlacesTheMeshAsTheSceneTransformWould) {
    const test::MeshGeometry cube = test::unitCube();
    tinygltf::Node node;
    node.translation = {0.4, -0.3, 0.2};
    node.rotation = {0.0, std::sin(M_PI / 12.0), 0.0, std::cos(M_PI / 12.0)};  // 30° about y
    const Scene fromFile = sceneFrom(sceneWith(meshField(FileKind::Glb, cube, node)));
    const Scene placed = sceneFrom(
        sceneWith(inlineFields(cube), R"(, "transform": {"translate": [0.4, -0.3, 0.2], "rotate": [0, 30, 0]})"));
    const Scene unplaced = sceneFrom(sceneWith(inlineFields(cube)));
    GLRenderer& renderer = rendererFor(GetParam());
    const Image file = renderer.render(fromFile, Readback::Float);
    const Image inlineImage = renderer.render(placed, Readback::Float);
    const Image unplacedImage = renderer.render(unplaced, Readback::Float);
    // Positions placed on the CPU in double, then rounded to float, against
    // the GL's float transform: the same pixels to within rounding.
    const CompareMetrics metrics = compareImages(file, inlineImage, nullptr);
    EXPECT_LE(metrics.meanError, 0.05 / 255.0);
    EXPECT_LE(metrics.fractionOver4, 0.002) << "at most a few edge pixels may flip";
    EXPECT_GT(largestDifference(file, unplacedImage), 0.3) << "the node's transform must move the cube";
    std::cout << "[ figures  ] node-placed against scene-placed on " << phongd::toString(GetParam()) << ": mean "
              << metrics.meanError * 255.0 << "/255, max " << metrics.maxError * 255.0 << "/255, "
              << metrics.fractionOver4 * 100.0 << " % of pixels over 4/255\n";
}

// Each triangle of `geometry` on its own three vertices, with its face's normal.
test::MeshGeometry flatFaced(const test::MeshGeometry& geometry) {
    test::MeshGeometry flat;
    for (std::size_t t = 0; t < geometry.indices.size(); t += 3) {
        glm::vec3 corner[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t p = geometry.indices[t + k];
            corner[k] = {geometry.positions[3 * p], geometry.positions[3 * p + 1], geometry.positions[3 * p + 2]};
        }
        const glm::vec3 normal = glm::normalize(glm::cross(corner[1] - corner[0], corner[2] - corner[0]));
        for (int k = 0; k < 3; ++k) {
            flat.positions.insert(flat.positions.end(), {corner[k].x, corner[k].y, corner[k].z});
            flat.normals.insert(flat.normals.end(), {normal.x, normal.y, normal.z});
            flat.indices.push_back(std::uint32_t(t + k));
        }
    }
    return flat;
}

// An OBJ cube without normals has hard edges (faces 90° apart, past the
// crease angle): it draws the very pixels of the inline cube with a normal
// per face, and not those of the inline cube without normals, which averages
// each corner's normal over its three faces (one smooth blob).
TEST_P(MeshFilePlacementGLTest, AnObjCubeWithoutNormalsDrawsFlatFaces) {
    const test::MeshGeometry cube = test::unitCube();
    ASSERT_TRUE(cube.normals.empty());
    const std::string transform = R"(, "transform": {"rotate": [10, 20, 0]})";
    GLRenderer& renderer = rendererFor(GetParam());
    const Image obj = renderer.render(sceneFrom(sceneWith(meshField(FileKind::Obj, cube), transform)), Readback::Float);
    const Image flat = renderer.render(sceneFrom(sceneWith(inlineFields(flatFaced(cube)), transform)), Readback::Float);
    const Image smooth = renderer.render(sceneFrom(sceneWith(inlineFields(cube), transform)), Readback::Float);
    ASSERT_EQ(obj.floats.size(), flat.floats.size());
    EXPECT_EQ(obj.floats, flat.floats);
    EXPECT_GT(*std::max_element(obj.floats.begin(), obj.floats.end()), 0.5f) << "not black";
    EXPECT_GT(largestDifference(obj, smooth), 0.1) << "smooth corners would shade the faces differently";
}

// A fine surface without normals (the UV sphere: neighbouring faces 11.25°
// apart, well within the crease angle) stays smooth: the OBJ draws the very
// pixels of the same positions and indices inline.
TEST_P(MeshFilePlacementGLTest, AnObjSphereWithoutNormalsDrawsTheInlineSpheresPixels) {
    test::MeshGeometry sphere = test::uvSphere(16);
    sphere.normals.clear();
    GLRenderer& renderer = rendererFor(GetParam());
    const Image obj = renderer.render(sceneFrom(sceneWith(meshField(FileKind::Obj, sphere))), Readback::Float);
    const Image inlineImage = renderer.render(sceneFrom(sceneWith(inlineFields(sphere))), Readback::Float);
    ASSERT_EQ(obj.floats.size(), inlineImage.floats.size());
    EXPECT_EQ(obj.floats, inlineImage.floats);
    EXPECT_GT(*std::max_element(obj.floats.begin(), obj.floats.end()), 0.5f) << "not black";
}

INSTANTIATE_TEST_SUITE_P(Backends, MeshFilePlacementGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
