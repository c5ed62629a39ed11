// A scene's file set (api/FileSet.h): which names are names, how a reference
// inside a file resolves against its folder, what climbs out of the set and is
// refused, the set's limits, and the glTF and OBJ loaders reading their other
// files (.bin, images, mtllib, map_Kd) from the set by name.
#include "FileSet.h"
#include "GltfLoader.h"
#include "MeshFileWriters.h"
#include "ObjLoader.h"
#include "OpenImageIOPlugin.h"
#include "SceneParser.h"
#include "TextureImages.h"

#include <gtest/gtest.h>

#include <string>

namespace phongd {
namespace {

using test::gltfModel;
using test::unitCube;

TEST(FileSetNames, PlainRelativePathsAreNames) {
    for (const char* name : {"engine.gltf", "models/engine.bin", "a b+c%20.png", "ünïcode.obj"}) {
        EXPECT_FALSE(fileNameProblem(name)) << name;
    }
}

TEST(FileSetNames, AnythingThatCouldReachOutsideIsNotAName) {
    for (const char* name : {"", "/etc/passwd", "../x.bin", "a/../../x", "a/./b", "a//b", "a/", "file:x",
                             "C:\\x.bin", "a\\b", "x\ny"}) {
        EXPECT_TRUE(fileNameProblem(name)) << name;
    }
    EXPECT_TRUE(fileNameProblem(std::string(kMaxFileNameBytes + 1, 'a')));
}

TEST(FileSetReferences, ResolveAgainstTheFolderOfTheirFile) {
    EXPECT_EQ(resolveReference("engine.gltf", "engine.bin").name, "engine.bin");
    EXPECT_EQ(resolveReference("models/engine.gltf", "engine.bin").name, "models/engine.bin");
    EXPECT_EQ(resolveReference("models/engine.gltf", "./tex/a.png").name, "models/tex/a.png");
    EXPECT_EQ(resolveReference("models/engine.gltf", "../shared.bin").name, "shared.bin");
    EXPECT_FALSE(resolveReference("models/engine.gltf", "../shared.bin").problem);
    EXPECT_EQ(resolveUriReference("m.gltf", "my%20buffer+1.bin").name, "my buffer+1.bin");
}

TEST(FileSetReferences, TraversalSchemesAndAbsolutePathsAreRefused) {
    struct Case {
        const char* from;
        const char* reference;
        const char* problem;
    };
    for (const Case& c : {Case{"a.gltf", "../secret.bin", "climbs out"},
                          Case{"models/a.gltf", "../../secret.bin", "climbs out"},
                          Case{"a.obj", "/etc/passwd", "absolute path"},
                          Case{"a.gltf", "file:///etc/passwd", "URL"},
                          Case{"a.gltf", "file:secret.bin", "URL"},
                          Case{"a.gltf", "http://example.com/a.bin", "URL"},
                          Case{"a.obj", "C:\\models\\a.mtl", "URL or a drive"},
                          Case{"a.obj", "tex\\a.png", "'\\'"},
                          Case{"a.gltf", "", "empty"}}) {
        const ResolvedName resolved = resolveReference(c.from, c.reference);
        ASSERT_TRUE(resolved.problem) << c.reference;
        EXPECT_NE(resolved.problem->find(c.problem), std::string::npos) << c.reference << ": " << *resolved.problem;
    }
    // Percent-encoding does not hide a climb or an absolute path.
    EXPECT_TRUE(resolveUriReference("a.gltf", "%2E%2E/secret.bin").problem);
    EXPECT_TRUE(resolveUriReference("a.gltf", "%2Fetc%2Fpasswd").problem);
    EXPECT_TRUE(resolveUriReference("a.gltf", "a%2").problem) << "a '%' without two hex digits";
}

// Two files of at most 10 bytes, 15 in all: small enough to pass each limit in turn.
Limits smallFileSetLimits() {
    Limits limits;
    limits.maxFiles = 2;
    limits.maxFileBytes = 10;
    limits.maxFileSetBytes = 15;
    return limits;
}

TEST(MemoryFileSet, RefusesBadNamesDuplicatesAndWhatPassesItsLimits) {
    MemoryFileSet files(smallFileSetLimits());
    EXPECT_TRUE(files.add("../a", "x"));
    EXPECT_FALSE(files.add("a", "0123456789"));
    EXPECT_TRUE(files.add("a", "x")) << "a second file of one name";
    EXPECT_TRUE(files.add("b", "01234567890")->overSize) << "over the per-file limit";
    EXPECT_TRUE(files.add("b", "012345")->overSize) << "over the per-set limit";
    EXPECT_FALSE(files.add("b", "01234"));
    EXPECT_FALSE(files.add("c", "")->overSize) << "over the file count";
    EXPECT_EQ(files.count(), 2u);
    EXPECT_EQ(files.totalBytes(), 15u);
    std::string problem;
    ASSERT_NE(files.find("a", problem), nullptr);
    EXPECT_EQ(*files.find("a", problem), "0123456789");
    EXPECT_EQ(files.find("c", problem), nullptr);
}

// Bytes added as a view (a request's parts) are the caller's own, not a copy,
// and are held to the same names and limits as bytes added by value.
TEST(MemoryFileSet, AViewIsTheCallersBytesUnderTheSameRules) {
    MemoryFileSet files(smallFileSetLimits());
    const std::string part = "0123456789", big = "01234567890", rest = "012345", fits = "01234";
    EXPECT_TRUE(files.addView("../a", part));
    EXPECT_FALSE(files.addView("a", part));
    EXPECT_TRUE(files.addView("a", fits)) << "a second file of one name";
    EXPECT_TRUE(files.addView("b", big)->overSize) << "over the per-file limit";
    EXPECT_TRUE(files.add("b", rest)->overSize) << "over the per-set limit, the view counted";
    EXPECT_FALSE(files.add("b", fits));
    EXPECT_FALSE(files.addView("c", fits)->overSize) << "over the file count";
    EXPECT_EQ(files.totalBytes(), 15u);
    std::string problem;
    EXPECT_EQ(files.find("a", problem), &part);
    ASSERT_NE(files.find("b", problem), nullptr);
    EXPECT_EQ(*files.find("b", problem), "01234");
}

TEST(GltfFileSet, ABufferInItsOwnFileIsReadFromTheSet) {
    const test::MeshGeometry cube = unitCube();
    const test::GltfFiles asset = test::gltfWithBufferFile(gltfModel(cube), "cube%20data.bin");
    MemoryFileSet files{Limits{}};
    ASSERT_FALSE(files.add("models/cube.gltf", asset.gltf));
    ASSERT_FALSE(files.add("models/cube data.bin", asset.bin));
    const LoadedMesh loaded = loadGltf(asset.gltf, files, "models/cube.gltf", Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    EXPECT_EQ(loaded.mesh.positions, cube.positions);
    EXPECT_EQ(loaded.mesh.indices, cube.indices);
}

TEST(GltfFileSet, AMissingBufferFileIsNamed) {
    const test::GltfFiles asset = test::gltfWithBufferFile(gltfModel(unitCube()), "cube.bin");
    MemoryFileSet files{Limits{}};
    ASSERT_FALSE(files.add("cube.bin.old", asset.bin));
    const LoadedMesh loaded = loadGltf(asset.gltf, files, "models/cube.gltf", Limits{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.problem->missingFile, "models/cube.bin");
    EXPECT_NE(loaded.problem->detail.find("buffers[0].uri names the file \"models/cube.bin\""), std::string::npos)
        << loaded.problem->detail;
}

TEST(GltfFileSet, AUriOutsideTheSetIsRefusedNotRead) {
    for (const char* uri : {"../cube.bin", "/etc/passwd", "file:///etc/passwd", "%2E%2E/cube.bin"}) {
        const test::GltfFiles asset = test::gltfWithBufferFile(gltfModel(unitCube()), uri);
        MemoryFileSet files{Limits{}};
        ASSERT_FALSE(files.add("cube.bin", asset.bin));
        const LoadedMesh loaded = loadGltf(asset.gltf, files, "cube.gltf", Limits{});
        ASSERT_FALSE(loaded.ok()) << uri;
        EXPECT_NE(loaded.problem->detail.find("buffers[0].uri"), std::string::npos) << loaded.problem->detail;
        EXPECT_TRUE(loaded.problem->missingFile.empty()) << uri << ": refused, not looked up";
    }
}

TEST(GltfFileSet, AnImageFileMustBeInTheSetToo) {
    tinygltf::Model model = gltfModel(unitCube());
    tinygltf::Image image;
    image.uri = "textures/logo.png";
    model.images.push_back(image);
    const test::GltfFiles asset = test::gltfWithBufferFile(model, "cube.bin");
    MemoryFileSet files{Limits{}};
    ASSERT_FALSE(files.add("cube.bin", asset.bin));
    LoadedMesh loaded = loadGltf(asset.gltf, files, "cube.gltf", Limits{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.problem->missingFile, "textures/logo.png");
    ASSERT_FALSE(files.add("textures/logo.png", "\x89PNG"));
    loaded = loadGltf(asset.gltf, files, "cube.gltf", Limits{});
    EXPECT_TRUE(loaded.ok()) << loaded.problem->detail;
}

TEST(ObjFileSet, MtllibAndMapKdAreReadFromTheSet) {
    const std::string obj = test::objOf(unitCube(), "red");  // "mtllib scene.mtl"
    const std::string mtl = "newmtl red\nKd 0.8 0.1 0.1\nmap_Kd tex/red.png\n";
    MemoryFileSet files{Limits{}};
    ASSERT_FALSE(files.add("box/scene.mtl", mtl));
    LoadedMesh loaded = loadObj(obj, files, "box/cube.obj", Limits{});
    ASSERT_FALSE(loaded.ok()) << "map_Kd's file is not there yet";
    EXPECT_EQ(loaded.problem->missingFile, "box/tex/red.png");
    // The map is decoded as well as found (a real PNG).
    installTextureDecoder();
    ASSERT_FALSE(files.add("box/tex/red.png", test::encodeImage(test::distinctTexels(), 4, 4, "png")));
    loaded = loadObj(obj, files, "box/cube.obj", Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    ASSERT_TRUE(loaded.material);
    EXPECT_NEAR(loaded.material->kd, 0.8, 1e-6);
}

TEST(ObjFileSet, ABackslashInAnObjOrMtlPathSeparatesFolders) {
    const std::string obj = test::objOf(unitCube(), "red");
    MemoryFileSet files{Limits{}};
    ASSERT_FALSE(files.add("scene.mtl", "newmtl red\nKd 0.8 0.1 0.1\nmap_Kd .\\tex\\red.png\n"));
    installTextureDecoder();
    ASSERT_FALSE(files.add("tex/red.png", test::encodeImage(test::distinctTexels(), 4, 4, "png")));
    const LoadedMesh loaded = loadObj(obj, files, "cube.obj", Limits{});
    EXPECT_TRUE(loaded.ok()) << loaded.problem->detail;
}

TEST(FileSetScenes, AFileOfOnlyDegenerateFacesIsRefusedAtItsField) {
    MemoryFileSet files{Limits{}};
    ASSERT_FALSE(files.add("line.obj", "v 0 0 0\nv 1 2 3\nv -1 -2 -3\nf 1 2 3\n"));
    ASSERT_FALSE(files.add("cube.obj", test::objOf(unitCube())));
    ParseResult result = parseScene(R"({"objects": [{"type": "mesh", "file": "line.obj"}]})", Limits{}, {}, files);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.problems.at(0).pointer, "/objects/0/file");
    EXPECT_NE(result.problems.at(0).detail.find("no face of non-zero area"), std::string::npos);
    result = parseScene(R"({"objects": [{"type": "mesh", "file": "cube.obj"}]})", Limits{}, {}, files);
    EXPECT_TRUE(result.ok());
}

TEST(ObjFileSet, AMissingOrEscapingMaterialLibraryIsRefused) {
    const std::string obj = test::objOf(unitCube(), "red");
    MemoryFileSet files{Limits{}};
    LoadedMesh loaded = loadObj(obj, files, "cube.obj", Limits{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.problem->missingFile, "scene.mtl");
    EXPECT_NE(loaded.problem->detail.find("mtllib names the file \"scene.mtl\""), std::string::npos);

    std::string escaping = obj;
    escaping.replace(escaping.find("mtllib scene.mtl"), 16, "mtllib ../scene.mtl");
    ASSERT_FALSE(files.add("scene.mtl", "newmtl red\nKd 1 0 0\n"));
    loaded = loadObj(escaping, files, "cube.obj", Limits{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.problem->detail.find("climbs out"), std::string::npos) << loaded.problem->detail;
}

}  // namespace
}  // namespace phongd
