// An OBJ's map_Kd and vt (api/ObjTextures.h, api/ObjLoader.cpp): vt read per
// corner and turned to Texture.h's convention (v' = 1 − v), corners of one
// position and different vt split into vertices that keep one shared normal,
// the map decoded from the file set with Repeat and Linear, and what is not
// drawn (some corner without vt, an OBJ sent without a file set) or refused.
#include "FileSet.h"
#include "ObjLoader.h"
#include "OpenImageIOPlugin.h"
#include "TextureImages.h"

#include <gtest/gtest.h>

#include <string>

namespace phongd {
namespace {

// A square of two triangles over four positions, no vn. Position 3 (1, 1, 0)
// is a corner of both triangles with a different vt in each, so it becomes
// two vertices; position 1 shares one vt and stays one.
const char* kSplitSquare = "mtllib m.mtl\n"
                           "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0.25 0.1\nvt 0 1\n"
                           "usemtl tex\nf 1/1 2/2 3/3\nf 1/1 3/4 4/5\n";
const char* kLibrary = "newmtl tex\nKd 0.8 0.8 0.8\nmap_Kd maps/t.png\n";

class ObjTexture : public testing::Test {
protected:
    void SetUp() override {
        installTextureDecoder();
        ASSERT_FALSE(files.add("obj/m.mtl", kLibrary));
        ASSERT_FALSE(files.add("obj/maps/t.png", test::encodeImage(test::distinctTexels(), 4, 4, "png")));
    }
    MemoryFileSet files{Limits{}};
};

TEST_F(ObjTexture, VtIsReadPerCornerFlippedAndSplitsItsPosition) {
    const LoadedMesh loaded = loadObj(kSplitSquare, files, "obj/square.obj", Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    const TriangleMesh& mesh = loaded.mesh;
    ASSERT_EQ(mesh.positions.size(), 5u * 3u) << "four positions, one of them with two vt";
    ASSERT_EQ(mesh.texcoords.size(), 5u * 2u);
    ASSERT_EQ(mesh.indices.size(), 6u);
    // Each corner's (u, 1 − v), as the file gives them corner by corner.
    const float expected[6][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 1}, {0.25f, 0.9f}, {0, 0}};
    for (int k = 0; k < 6; ++k) {
        SCOPED_TRACE(k);
        EXPECT_FLOAT_EQ(mesh.texcoords[2 * mesh.indices[k]], expected[k][0]);
        EXPECT_FLOAT_EQ(mesh.texcoords[2 * mesh.indices[k] + 1], expected[k][1]);
    }
    // The two vertices of position 3 are one point, shaded alike: the normal
    // is over every face that shares the position, not per split vertex.
    const std::uint32_t a = mesh.indices[2], b = mesh.indices[4];
    ASSERT_NE(a, b);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(mesh.positions[3 * a + c], mesh.positions[3 * b + c]);
        EXPECT_FLOAT_EQ(mesh.normals[3 * a + c], mesh.normals[3 * b + c]);
    }
    EXPECT_FLOAT_EQ(mesh.normals[3 * a + 2], 1.0f);
    // One material: the object's own, with its map.
    ASSERT_TRUE(loaded.material);
    ASSERT_TRUE(loaded.material->colorTexture);
    const Texture& texture = *loaded.material->colorTexture;
    EXPECT_EQ(texture.width, 4);
    EXPECT_EQ(texture.height, 4);
    EXPECT_EQ(texture.wrapU, TextureWrap::Repeat);
    EXPECT_EQ(texture.wrapV, TextureWrap::Repeat);
    EXPECT_EQ(texture.filter, TextureFilter::Linear);
    // Texel (1, 2): green 60·2 + 10 = 130 of 255, in linear intensity.
    EXPECT_NEAR(texture.texels[3 * (2 * 4 + 1) + 1], srgbToLinear(130), 1e-6);
}

TEST_F(ObjTexture, EachUsemtlGroupKeepsItsOwnMap) {
    ASSERT_FALSE(files.add("obj/two.mtl", "newmtl tex\nKd 1 1 1\nmap_Kd maps/t.png\nnewmtl plain\nKd 0 0 1\n"));
    const std::string obj = "mtllib two.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                            "usemtl plain\nf 1/1 3/3 4/4\nusemtl tex\nf 1/1 2/2 3/3\n";
    const LoadedMesh loaded = loadObj(obj, files, "obj/two.obj", Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    ASSERT_EQ(loaded.mesh.parts.size(), 2u);
    EXPECT_FALSE(loaded.mesh.parts[0].material.colorTexture) << "\"plain\" names no map";
    EXPECT_TRUE(loaded.mesh.parts[1].material.colorTexture);
    EXPECT_EQ(loaded.mesh.texcoords.size(), 2 * loaded.mesh.positions.size() / 3);
}

TEST_F(ObjTexture, ACornerWithoutVtLeavesTheMapsUndrawnAndNothingSplit) {
    std::string obj = kSplitSquare;
    obj.replace(obj.find("f 1/1 3/4 4/5"), 13, "f 1/1 3/4 4");
    const LoadedMesh loaded = loadObj(obj, files, "obj/square.obj", Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    EXPECT_TRUE(loaded.mesh.texcoords.empty());
    EXPECT_EQ(loaded.mesh.positions.size(), 4u * 3u);
    ASSERT_TRUE(loaded.material);
    EXPECT_FALSE(loaded.material->colorTexture);
}

TEST_F(ObjTexture, AnObjSentWithoutAFileSetDrawsNoMap) {
    const LoadedMesh loaded = loadObj(kSplitSquare, std::string_view(kLibrary), Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    EXPECT_TRUE(loaded.mesh.texcoords.empty());
    ASSERT_TRUE(loaded.material);
    EXPECT_FALSE(loaded.material->colorTexture);
}

TEST_F(ObjTexture, AMapThatDoesNotDecodeOrPassesALimitIsRefusedByName) {
    MemoryFileSet bad{Limits{}};
    ASSERT_FALSE(bad.add("obj/m.mtl", kLibrary));
    ASSERT_FALSE(bad.add("obj/maps/t.png", "\x89PNG not really"));
    LoadedMesh loaded = loadObj(kSplitSquare, bad, "obj/square.obj", Limits{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.problem->field, "obj");
    EXPECT_NE(loaded.problem->detail.find("map_Kd \"maps/t.png\""), std::string::npos) << loaded.problem->detail;
    EXPECT_TRUE(loaded.mesh.positions.empty());

    Limits small;
    small.maxTexturePixels = 15;  // the map has 16
    loaded = loadObj(kSplitSquare, files, "obj/square.obj", small);
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.problem->detail.find("map_Kd"), std::string::npos) << loaded.problem->detail;
}

TEST_F(ObjTexture, AVtIndexPastTheLastIsRefused) {
    std::string obj = kSplitSquare;
    obj.replace(obj.find("4/5"), 3, "4/9");
    const LoadedMesh loaded = loadObj(obj, files, "obj/square.obj", Limits{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.problem->detail.find("face 2 uses texture coordinate 9 of 5"), std::string::npos)
        << loaded.problem->detail;
}

}  // namespace
}  // namespace phongd
