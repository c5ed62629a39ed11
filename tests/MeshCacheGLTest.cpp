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

// A scene of one inline mesh, a tetrahedron scaled by `size`, in `color`, at `x`.
std::string tetrahedronScene(double size, const std::string& color, double x) {
    const std::string s = std::to_string(size);
    return R"({"image": {"width": 64, "height": 64}, "camera": {"position": [0, 0, 4]},
        "render": {"shading": "phong"},
        "objects": [{"type": "mesh", "transform": {"translate": [)" + std::to_string(x) + R"(, 0, 0]},
        "material": {"color": )" + color + R"(},
        "positions": [)" + s + "," + s + "," + s + ",-" + s + ",-" + s + "," + s + ",-" + s + "," + s + ",-" + s + "," + s +
           ",-" + s + ",-" + s + R"(], "indices": [0,1,2, 0,3,1, 0,2,3, 1,3,2]}]})";
}

TEST(MeshCacheGLTest, AnInlineMeshSentAgainIsNotUploadedAgain) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    const Scene first = test::sceneFrom(tetrahedronScene(0.8, "[0.9, 0.3, 0.2]", 0.0));
    // The same triangles, placed and painted otherwise: the same content.
    const Scene moved = test::sceneFrom(tetrahedronScene(0.8, "[0.2, 0.4, 0.9]", 0.3));
    const Scene other = test::sceneFrom(tetrahedronScene(0.6, "[0.9, 0.3, 0.2]", 0.0));

    const Image firstImage = renderer.render(first);
    const std::size_t uploads = renderer.meshUploadCount();
    const Image movedImage = renderer.render(moved);
    const Image again = renderer.render(first);
    EXPECT_EQ(renderer.meshUploadCount(), uploads) << "the same mesh content was uploaded again";
    EXPECT_EQ(again.bytes, firstImage.bytes);
    EXPECT_NE(movedImage.bytes, firstImage.bytes) << "the cached mesh must still take its object's place and colour";

    const Image otherImage = renderer.render(other);
    EXPECT_EQ(renderer.meshUploadCount(), uploads + 1) << "another mesh content must be uploaded";

    // What a renderer with nothing cached draws: a cache hit changes no pixel.
    GLRenderer fresh(ContextOptions{}, Limits{}, GLRendererOptions::oneFrame());
    EXPECT_EQ(fresh.render(moved).bytes, movedImage.bytes);
    EXPECT_EQ(fresh.render(other).bytes, otherImage.bytes);
    EXPECT_NE(otherImage.bytes, firstImage.bytes);
}

}  // namespace
}  // namespace phongd
