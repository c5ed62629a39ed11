// The tessellated meshes a renderer keeps between frames stay within a cap
// in bytes, however many levels the scenes ask for.
#include "GLTestSupport.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace phongd {
namespace {

TEST(MeshCacheGLTest, TheMeshCacheKeepsToItsByteCap) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    std::size_t largest = 0;
    for (int level = 100; level <= 300; level += 25) {
        const Scene scene = test::sceneFrom(R"({"image": {"width": 64, "height": 64}, "render": {"tessellation": )" +
                                            std::to_string(level) + R"(}, "objects": [{"type": "box"}]})");
        renderer.render(scene);
        EXPECT_LE(renderer.cachedMeshBytes(), GLRenderer::kMeshCacheBytes) << "after level " << level;
        largest = std::max(largest, renderer.cachedMeshBytes());
    }
    EXPECT_GT(largest, GLRenderer::kMeshCacheBytes / 4) << "the cache should still keep meshes";
}

}  // namespace
}  // namespace phongd
