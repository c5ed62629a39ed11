// The tessellated meshes a renderer keeps between frames stay within a cap
// in bytes, however many levels the scenes ask for.
#include "GLTestSupport.h"
#include "GpuMesh.h"
#include "Tessellation.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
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

// A flat-shaded box at `level`, lit by a directional light with no specular:
// its flat shading is then the same at every level (N·L per face, nothing
// that depends on where on the face a triangle lies).
Scene flatBox(int level) {
    return test::sceneFrom(R"({"image": {"width": 64, "height": 64}, "camera": {"position": [1.6, 1.2, 2.2]},
        "lights": [{"type": "directional", "direction": [-0.4, -1, -0.7]}],
        "render": {"shading": "flat", "tessellation": )" +
                           std::to_string(level) + R"(},
        "objects": [{"type": "box", "material": {"ks": 0}}]})");
}

TEST(MeshCacheGLTest, AFineFlatMeshIsNotCopiedWholeOnTheHeapWhileUploaded) {
    // Level 300: 1,080,000 triangles, 130 MB of flat form, uploaded in 17 chunks.
    const int level = 300;
    GLRenderer renderer(ContextOptions{}, Limits{}, GLRendererOptions::oneFrame());
    const Image fine = renderer.render(flatBox(level));

    const MeshData smooth = tessellate(Box{}, level);
    const std::size_t flatBytes = GpuMesh::bytesFor(smooth, MeshForm::Flat);
    const std::size_t chunkBytes = GpuMesh::kFlatChunkTriangles * (27 * sizeof(float) + 3 * sizeof(std::uint32_t));
    ASSERT_GT(flatBytes, GLRenderer::kMeshCacheBytes) << "the test needs a mesh over the cache's cap";
    EXPECT_GE(renderer.lastFrameMeshPeakBytes(), flatBytes) << "GL's copy is counted";
    // The CPU-side smooth mesh, GL's copy and one chunk; a whole flat copy
    // beside them would add another flatBytes.
    EXPECT_LE(renderer.lastFrameMeshPeakBytes(), heapBytes(smooth) + flatBytes + chunkBytes);
    EXPECT_LE(renderer.cachedMeshBytes(), GLRenderer::kMeshCacheBytes) << "dropped after its frame";

    // Every chunk landed where it belongs: the same picture as one triangle a face.
    const Image coarse = renderer.render(flatBox(1));
    ASSERT_EQ(fine.bytes.size(), coarse.bytes.size());
    int lit = 0, differing = 0;
    for (std::size_t i = 0; i < fine.bytes.size(); ++i) {
        if (i % 4 == 3) continue;  // alpha
        lit += coarse.bytes[i] > 20;
        // 1/255 of rounding; a pixel on a box edge may go to either face.
        differing += std::abs(int(fine.bytes[i]) - int(coarse.bytes[i])) > 1;
    }
    EXPECT_GT(lit, 64 * 64 / 4) << "the box must be drawn, lit";
    EXPECT_LE(differing, 3 * 64) << "a chunk of the flat form is missing or misplaced";
}

TEST(MeshCacheGLTest, TheCacheMakesRoomBeforeAMeshIsMade) {
    // Two flat boxes of 58 MB each: together over the 96 MiB cap, so the first
    // must go before the second is uploaded, not after its frame.
    GLRenderer renderer(ContextOptions{}, Limits{}, GLRendererOptions::oneFrame());
    renderer.render(flatBox(200));
    const std::size_t first = renderer.cachedMeshBytes();
    ASSERT_GT(first, GLRenderer::kMeshCacheBytes / 2);
    renderer.render(flatBox(199));
    EXPECT_LE(renderer.lastFrameMeshPeakBytes(), GLRenderer::kMeshCacheBytes);
    EXPECT_GT(renderer.lastFrameMeshPeakBytes(), GLRenderer::kMeshCacheBytes / 2);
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
