// A scene with its files, end to end: multipart/form-data to a real server
// with curl's -F, and `phongd render` reading the files beside the scene. A
// glTF in two files (.gltf and .bin) draws what the same asset in one .glb
// draws; a missing file is a 422 naming it; every way out of the file set
// ('..', an absolute path, a file: URI, a symbolic link out of the folder) is
// refused, and the server goes on rendering.
#include "CliProcess.h"
#include "DecodedImage.h"
#include "MeshFileWriters.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace phongd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

// A 64×64 view of a unit cube, turned so three faces show, lit from the front.
std::string cubeScene(const std::string& meshFields) {
    return R"({"image": {"width": 64, "height": 64},
  "camera": {"position": [2, 1.5, 2.5]},
  "lights": [{"type": "directional", "direction": [-1, -1.5, -2]}],
  "objects": [{"type": "mesh", )" + meshFields + R"(, "shading": "flat"}]})";
}

std::string readBytes(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// Pixels that see the cube: channel 0 over the black background.
int litPixels(const test::DecodedImage& image) {
    int lit = 0;
    for (int y = 0; y < image.spec.height; ++y) {
        for (int x = 0; x < image.spec.width; ++x) lit += image.at(x, y, 0) > 0.02f;
    }
    return lit;
}

bool hasPointer(const json& problem, const std::string& pointer, const std::string& detailPart) {
    for (const json& e : problem.value("errors", json::array())) {
        if (e.value("pointer", "") == pointer && e.value("detail", "").find(detailPart) != std::string::npos) return true;
    }
    return false;
}

class FileSetHttpGLTest : public testing::Test {
protected:
    static void SetUpTestSuite() {
        server = new ServerProcess(
            {"--workers", "1", "--max-body-bytes", "1048576", "--max-files", "4", "--max-file-bytes", "4096"});
        folder = fs::temp_directory_path() / ("phongd-fileset-" + std::to_string(::getpid()));
        fs::create_directories(folder / "outside");
        const test::GltfFiles cube = test::gltfWithBufferFile(test::gltfModel(test::unitCube()), "cube.bin");
        write("cube.gltf", cube.gltf);
        write("cube.bin", cube.bin);
        write("cube.glb", test::glbOf(test::gltfModel(test::unitCube())));
        write("large.bin", std::string(5000, 'x'));
        // The same asset, a cube moved by half its size: other bytes in cube.bin.
        test::MeshGeometry moved = test::unitCube();
        for (std::size_t i = 0; i < moved.positions.size(); i += 3) moved.positions[i] += 0.5f;
        write("moved/cube.bin", test::gltfWithBufferFile(test::gltfModel(moved), "cube.bin").bin);
    }
    static void TearDownTestSuite() {
        delete server;
        server = nullptr;
        fs::remove_all(folder);
    }
    static void write(const std::string& name, const std::string& bytes) {
        fs::create_directories((folder / name).parent_path());
        std::ofstream(folder / name, std::ios::binary) << bytes;
    }
    // POST a multipart scene: the scene text, and -F name=@file for each part.
    static HttpAnswer post(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& parts,
                           const std::string& route = "/v1/render") {
        write("scene.json", scene);
        std::vector<std::string> arguments{"-F", "scene=@" + (folder / "scene.json").string()};
        for (const auto& [name, file] : parts) {
            arguments.push_back("-F");
            arguments.push_back(name + "=@" + (folder / file).string());
        }
        arguments.push_back(server->url(route));
        return server->curl(arguments);
    }
    static test::DecodedImage imageOf(const HttpAnswer& answer) {
        EXPECT_EQ(answer.status, 200) << answer.body;
        return test::decodeImage(answer.body.data(), answer.body.size(), "png");
    }
    static json problemOf(const HttpAnswer& answer) {
        EXPECT_EQ(answer.header("content-type"), "application/problem+json") << answer.body;
        return json::parse(answer.body, nullptr, false);
    }
    static void expectStillRenders() {
        ASSERT_TRUE(server->alive());
        const test::DecodedImage image =
            imageOf(post(cubeScene(R"("file": "cube.gltf")"), {{"cube.gltf", "cube.gltf"}, {"cube.bin", "cube.bin"}}));
        ASSERT_TRUE(image.ok);
        EXPECT_GT(litPixels(image), 200);
    }

    static ServerProcess* server;
    static fs::path folder;
};

ServerProcess* FileSetHttpGLTest::server = nullptr;
fs::path FileSetHttpGLTest::folder;

TEST_F(FileSetHttpGLTest, AGltfAndItsBinDrawWhatTheSameAssetAsOneGlbDraws) {
    const test::DecodedImage parts =
        imageOf(post(cubeScene(R"("file": "cube.gltf")"), {{"cube.gltf", "cube.gltf"}, {"cube.bin", "cube.bin"}}));
    const test::DecodedImage glb = imageOf(post(cubeScene(R"("file": "cube.glb")"), {{"cube.glb", "cube.glb"}}));
    ASSERT_TRUE(parts.ok && glb.ok);
    // A 64×64 view of a unit cube at this distance covers some 900 pixels; a
    // black image (nothing drawn) has none.
    EXPECT_GT(litPixels(parts), 400);
    EXPECT_EQ(parts.pixels, glb.pixels) << "the same triangles, the same pixels";
}

TEST_F(FileSetHttpGLTest, CompareTakesAFileSetToo) {
    const HttpAnswer answer = post(cubeScene(R"("file": "cube.gltf")"),
                                   {{"cube.gltf", "cube.gltf"}, {"cube.bin", "cube.bin"}}, "/v1/compare");
    ASSERT_EQ(answer.status, 200) << answer.body;
    const json comparison = json::parse(answer.body, nullptr, false);
    ASSERT_FALSE(comparison.is_discarded()) << answer.body;
}

TEST_F(FileSetHttpGLTest, ADifferentFileIsADifferentSceneNotACachedImage) {
    const HttpAnswer first =
        post(cubeScene(R"("file": "cube.gltf")"), {{"cube.gltf", "cube.gltf"}, {"cube.bin", "cube.bin"}});
    const HttpAnswer moved =
        post(cubeScene(R"("file": "cube.gltf")"), {{"cube.gltf", "cube.gltf"}, {"cube.bin", "moved/cube.bin"}});
    ASSERT_EQ(first.status, 200);
    ASSERT_EQ(moved.status, 200);
    EXPECT_NE(first.header("etag"), moved.header("etag"));
    EXPECT_NE(imageOf(first).pixels, imageOf(moved).pixels);
}

TEST_F(FileSetHttpGLTest, AMissingFileIs422NamingTheFieldAndTheFile) {
    HttpAnswer answer = post(cubeScene(R"("file": "cube.gltf")"), {{"cube.gltf", "cube.gltf"}});
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasPointer(problemOf(answer), "/objects/0/file", "\"cube.bin\", which is not among the scene's files"))
        << answer.body;
    answer = post(cubeScene(R"("file": "engine.gltf")"), {{"cube.bin", "cube.bin"}});
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasPointer(problemOf(answer), "/objects/0/file", "\"engine.gltf\"")) << answer.body;
    expectStillRenders();
}

TEST_F(FileSetHttpGLTest, TraversalIsRefusedAndNothingOutsideIsRead) {
    // The .gltf's buffer uri tries each way out of the request's files.
    for (const char* uri : {"../cube.bin", "/etc/passwd", "file:///etc/passwd", "%2E%2E/cube.bin"}) {
        write("escape.gltf", test::gltfWithBufferFile(test::gltfModel(test::unitCube()), uri).gltf);
        const HttpAnswer answer =
            post(cubeScene(R"("file": "escape.gltf")"), {{"escape.gltf", "escape.gltf"}, {"cube.bin", "cube.bin"}});
        ASSERT_EQ(answer.status, 422) << uri << ": " << answer.body;
        EXPECT_TRUE(hasPointer(problemOf(answer), "/objects/0/file", "buffers[0].uri")) << answer.body;
    }
    // So do the scene's own name and a part's name.
    for (const char* name : {"../cube.gltf", "/etc/passwd", "file:cube.gltf"}) {
        const HttpAnswer answer = post(cubeScene("\"file\": \"" + std::string(name) + "\""), {{"cube.bin", "cube.bin"}});
        ASSERT_EQ(answer.status, 422) << name << ": " << answer.body;
        EXPECT_TRUE(hasPointer(problemOf(answer), "/objects/0/file", "")) << answer.body;
    }
    const HttpAnswer part = post(cubeScene(R"("file": "cube.gltf")"), {{"../cube.gltf", "cube.gltf"}});
    ASSERT_EQ(part.status, 422) << part.body;
    EXPECT_NE(problemOf(part).value("detail", "").find("the part \"../cube.gltf\""), std::string::npos) << part.body;
    expectStillRenders();
}

TEST_F(FileSetHttpGLTest, AMultipartRequestWithoutASceneIs422) {
    const HttpAnswer answer =
        server->curl({"-F", "cube.bin=@" + (folder / "cube.bin").string(), server->url("/v1/render")});
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_NE(problemOf(answer).value("detail", "").find("a part named \"scene\""), std::string::npos);
    expectStillRenders();
}

TEST_F(FileSetHttpGLTest, AFileOverTheLimitIs413AndOneFileTooManyIs422) {
    // --max-file-bytes 4096: 5000 bytes is over; --max-files 4: five files are one too many.
    HttpAnswer answer = post(cubeScene(R"("file": "cube.gltf")"),
                             {{"cube.gltf", "cube.gltf"}, {"cube.bin", "cube.bin"}, {"large.bin", "large.bin"}});
    ASSERT_EQ(answer.status, 413) << answer.body;
    EXPECT_NE(problemOf(answer).value("detail", "").find("the part \"large.bin\" has 5000 bytes"), std::string::npos)
        << answer.body;
    answer = post(cubeScene(R"("file": "cube.gltf")"), {{"cube.gltf", "cube.gltf"}, {"cube.bin", "cube.bin"},
                                                         {"a.bin", "cube.bin"}, {"b.bin", "cube.bin"},
                                                         {"c.bin", "cube.bin"}});
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_NE(problemOf(answer).value("detail", "").find("one file too many"), std::string::npos) << answer.body;
    expectStillRenders();
}

// `phongd render` reads the same names from the scene file's folder.
class FileSetCliGLTest : public testing::Test {
protected:
    void SetUp() override {
        m_folder = fs::temp_directory_path() / ("phongd-fileset-cli-" + std::to_string(::getpid()));
        fs::create_directories(m_folder / "scene" / "parts");
        fs::create_directories(m_folder / "outside");
        const test::GltfFiles cube = test::gltfWithBufferFile(test::gltfModel(test::unitCube()), "cube.bin");
        std::ofstream(m_folder / "scene" / "parts" / "cube.gltf", std::ios::binary) << cube.gltf;
        std::ofstream(m_folder / "scene" / "parts" / "cube.bin", std::ios::binary) << cube.bin;
        std::ofstream(m_folder / "outside" / "cube.bin", std::ios::binary) << cube.bin;
        std::ofstream(m_folder / "outside" / "cube.gltf", std::ios::binary) << cube.gltf;
    }
    void TearDown() override { fs::remove_all(m_folder); }

    int render(const std::string& meshFields) {
        std::ofstream(m_folder / "scene" / "scene.json") << cubeScene(meshFields);
        return test::waitForPhongd(test::startPhongd(
            {"render", (m_folder / "scene" / "scene.json").string(), "-o", (m_folder / "out.png").string()}, "",
            (m_folder / "stdout").string(), (m_folder / "stderr").string()));
    }
    std::string err() const { return readBytes(m_folder / "stderr"); }

    fs::path m_folder;
};

TEST_F(FileSetCliGLTest, ReadsTheFilesBesideTheScene) {
    ASSERT_EQ(render(R"("file": "parts/cube.gltf")"), 0) << err();
    const std::string png = readBytes(m_folder / "out.png");
    const test::DecodedImage image = test::decodeImage(png.data(), png.size(), "png");
    ASSERT_TRUE(image.ok);
    EXPECT_GT(litPixels(image), 400);
}

TEST_F(FileSetCliGLTest, RefusesEveryPathThatLeavesTheScenesFolder) {
    for (const char* name : {"../outside/cube.gltf", "/etc/passwd", "file:parts/cube.gltf"}) {
        EXPECT_EQ(render("\"file\": \"" + std::string(name) + "\""), 2) << name;
        EXPECT_NE(err().find("/objects/0/file"), std::string::npos) << err();
    }
    // A symbolic link out of the folder, as the mesh file and as its .bin.
    fs::create_symlink(m_folder / "outside" / "cube.gltf", m_folder / "scene" / "linked.gltf");
    EXPECT_EQ(render(R"("file": "linked.gltf")"), 2);
    EXPECT_NE(err().find("leads out of the scene's folder"), std::string::npos) << err();
    fs::remove(m_folder / "scene" / "parts" / "cube.bin");
    fs::create_symlink(m_folder / "outside" / "cube.bin", m_folder / "scene" / "parts" / "cube.bin");
    EXPECT_EQ(render(R"("file": "parts/cube.gltf")"), 2);
    EXPECT_NE(err().find("leads out of the scene's folder"), std::string::npos) << err();
    // A link that stays inside is followed.
    fs::remove(m_folder / "scene" / "parts" / "cube.bin");
    fs::copy_file(m_folder / "outside" / "cube.bin", m_folder / "scene" / "real.bin");
    fs::create_symlink(m_folder / "scene" / "real.bin", m_folder / "scene" / "parts" / "cube.bin");
    EXPECT_EQ(render(R"("file": "parts/cube.gltf")"), 0) << err();
}

}  // namespace
}  // namespace phongd
