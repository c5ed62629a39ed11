// The texel lookup of api/Texture.h on both paths: a glTF quad with a 4 × 4
// texture of 16 distinct colours, its texture coordinates running past [0, 1]
// so every wrap mode is exercised, drawn by GL (its sampler) and by the
// reference (sampleTexture), for each filter and wrap.
#include "GLTestSupport.h"
#include "OpenImageIOPlugin.h"
#include "MeshFileWriters.h"
#include "SceneComparison.h"
#include "TestSupport.h"
#include "TextureImages.h"

#include <gtest/gtest.h>

#include <iostream>

namespace phongd {
namespace {

// A quad in z = 0 over [−1, 1]², uv from (−0.6, −0.4) to (1.7, 1.3), one
// primitive, its material's baseColorTexture the PNG in a buffer view.
std::string texturedQuad(int wrap, int filter) {
    test::MeshGeometry quad;
    quad.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    quad.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    quad.indices = {0, 1, 2, 0, 2, 3};
    tinygltf::Model model = test::gltfModel(quad, {}, std::vector<double>{1, 1, 1, 1});
    std::vector<unsigned char>& data = model.buffers[0].data;
    const std::vector<float> uv = {-0.6f, 1.3f, 1.7f, 1.3f, 1.7f, -0.4f, -0.6f, -0.4f};
    const std::size_t uvOffset = data.size();
    test::appendBytes(data, uv.data(), uv.size() * sizeof(float));
    model.meshes[0].primitives[0].attributes["TEXCOORD_0"] = test::addAccessor(
        model, uvOffset, uv.size() * sizeof(float), 4, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT,
        TINYGLTF_TARGET_ARRAY_BUFFER);
    const std::string png = test::encodeImage(test::distinctTexels(), 4, 4, "png");
    const std::size_t imageOffset = data.size();
    test::appendBytes(data, png.data(), png.size());
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = imageOffset;
    view.byteLength = png.size();
    model.bufferViews.push_back(view);
    tinygltf::Image image;
    image.bufferView = int(model.bufferViews.size()) - 1;
    image.mimeType = "image/png";
    model.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.wrapS = sampler.wrapT = wrap;
    sampler.magFilter = filter;
    model.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    model.textures.push_back(texture);
    model.materials[0].pbrMetallicRoughness.baseColorTexture.index = 0;
    model.materials[0].pbrMetallicRoughness.metallicFactor = 0.0;
    return encodeBase64(test::glbOf(model));
}

using SamplerParam = std::tuple<int, int, Backend>;  // wrap, filter, backend

class TextureGLTest : public testing::TestWithParam<SamplerParam> {
protected:
    // The scene is parsed before any renderer (which installs it) is made.
    void SetUp() override { installTextureDecoder(); }
};

TEST_P(TextureGLTest, GLSamplesAsTheSpecificationSays) {
    const auto [wrap, filter, backend] = GetParam();
    for (const char* shading : {"phong", "gouraud"}) {
        SCOPED_TRACE(shading);
        // Slightly turned, so no pixel centre lies on a texel edge by construction.
        const Scene scene = test::sceneFrom(R"({"image": {"width": 96, "height": 96},
            "camera": {"position": [0.05, -0.03, 2.6], "target": [0, 0, 0], "fov_y": 50},
            "lights": [{"type": "directional", "direction": [0, 0, -1]}],
            "objects": [{"type": "mesh", "gltf": ")" + texturedQuad(wrap, filter) + R"(",
                         "material": {"ks": 0, "ka": 0.2, "kd": 0.8}}],
            "render": {"shading": ")" + shading + R"("}})");
        ASSERT_EQ(scene.objects.size(), 1u);
        const TriangleMesh& mesh = std::get<TriangleMesh>(scene.objects[0].shape);
        ASSERT_EQ(mesh.texcoords.size(), 8u);
        ASSERT_TRUE(scene.objects[0].material.colorTexture);
        const Comparison comparison = compareWithReference(test::rendererFor(backend), scene);
        ASSERT_GT(comparison.interior.pixels, 5000);
        // No specular and N = L: lighting is constant (ka + kd), so Gouraud and
        // Phong both agree with the reference but for the texel lookup.
        // Bilinear: the two paths' filter arithmetic (float against double) and
        // perspective-correct uv in float: well under 1/255.
        // Nearest: a pixel whose centre lies within float rounding of a texel
        // edge may take the neighbour: allowed for 0.5 % of the interior.
        if (filter == TINYGLTF_TEXTURE_FILTER_LINEAR) {
            EXPECT_LE(comparison.interior.maxError, 1.0 / 255.0)
                << "worst at (" << comparison.interior.worstX << ", " << comparison.interior.worstRow << ")";
        } else {
            EXPECT_LE(comparison.interior.fractionOver1, 0.005);
        }
        EXPECT_LE(comparison.interior.meanError, 0.05 / 255.0);
        // Not flat: the texture's 16 colours show.
        float lo = 1.0f, hi = 0.0f;
        for (std::size_t i = 0; i < comparison.methodImage.floats.size(); i += 4) {
            lo = std::min(lo, comparison.methodImage.floats[i + 1]);
            hi = std::max(hi, comparison.methodImage.floats[i + 1]);
        }
        EXPECT_GT(hi - lo, 0.4f) << "the texture's green runs from 10 to 190 of 255";
        std::cout << "[ figures  ] wrap " << wrap << " filter " << filter << " " << shading << " on "
                  << toString(backend) << ": interior max " << comparison.interior.maxError * 255.0 << "/255, "
                  << comparison.interior.fractionOver1 * 100.0 << " % over 1/255\n";
    }
}

INSTANTIATE_TEST_SUITE_P(
    Samplers, TextureGLTest,
    testing::Combine(testing::Values(TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE,
                                     TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT),
                     testing::Values(TINYGLTF_TEXTURE_FILTER_NEAREST, TINYGLTF_TEXTURE_FILTER_LINEAR),
                     testing::Values(Backend::Egl, Backend::OsMesa)),
    [](const testing::TestParamInfo<SamplerParam>& p) {
        const int wrapMode = std::get<0>(p.param);
        const int filterMode = std::get<1>(p.param);
        return std::string(wrapMode == TINYGLTF_TEXTURE_WRAP_REPEAT ? "repeat"
                           : wrapMode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE ? "clamp"
                                                                              : "mirrored") +
               (filterMode == TINYGLTF_TEXTURE_FILTER_NEAREST ? "_nearest_" : "_linear_") + toString(std::get<2>(p.param));
    });

}  // namespace
}  // namespace phongd
