// Meshes uploaded once (PUT /v1/meshes) and named by id in later scenes, end
// to end with a real server and curl: each kind of body (a .glb, an inline
// mesh's JSON, a file set) is stored under the SHA-256 a client can compute
// itself and draws what the same mesh sent with the scene draws; a mesh the
// store does not hold (never uploaded, or dropped for room) is a 422 at the
// field, "unknown mesh, upload it"; a bad upload is refused, stores nothing,
// and the server goes on; /metrics counts uploads, hits, misses, evictions
// and bytes.
#include "DecodedImage.h"
#include "MeshFileWriters.h"
#include "SceneDigest.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace phongd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

// A 64×64 view of a unit cube, turned so three faces show, lit from the front.
std::string uploadedCubeScene(const std::string& meshFields) {
    return R"({"image": {"width": 64, "height": 64},
  "camera": {"position": [2, 1.5, 2.5]},
  "lights": [{"type": "directional", "direction": [-1, -1.5, -2]}],
  "objects": [{"type": "mesh", )" + meshFields + R"(, "shading": "flat"}]})";
}

std::string meshField(const std::string& id) { return "\"mesh\": \"" + id + "\""; }

int litPixelCount(const test::DecodedImage& image) {
    int lit = 0;
    for (int y = 0; y < image.spec.height; ++y) {
        for (int x = 0; x < image.spec.width; ++x) lit += image.at(x, y, 0) > 0.02f;
    }
    return lit;
}

bool hasProblemAt(const json& problem, const std::string& pointer, const std::string& detailPart) {
    for (const json& e : problem.value("errors", json::array())) {
        if (e.value("pointer", "") == pointer && e.value("detail", "").find(detailPart) != std::string::npos) return true;
    }
    return false;
}

json inlineMesh(const test::MeshGeometry& mesh) {
    return {{"positions", mesh.positions}, {"normals", mesh.normals}, {"indices", mesh.indices}};
}

class MeshUploadGLTest : public testing::Test {
protected:
    static void SetUpTestSuite() {
        folder = fs::temp_directory_path() / ("phongd-mesh-upload-" + std::to_string(::getpid()));
        fs::create_directories(folder);
        write("cube.glb", test::glbOf(test::gltfModel(test::unitCube())));
        const test::GltfFiles parts = test::gltfWithBufferFile(test::gltfModel(test::unitCube()), "cube.bin");
        write("cube.gltf", parts.gltf);
        write("cube.bin", parts.bin);
        test::MeshGeometry moved = test::unitCube();
        for (std::size_t i = 0; i < moved.positions.size(); i += 3) moved.positions[i] += 0.5f;
        write("moved.glb", test::glbOf(test::gltfModel(moved)));
        write("cube.json", inlineMesh(test::unitCube()).dump());
        write("garbage.glb", "glTF but not really");
        // One cube takes 496 bytes as MeshStore counts them: room for one, not two.
        small = new ServerProcess({"--workers", "1", "--mesh-store-bytes", "800"});
        server = new ServerProcess({"--workers", "1"});
    }
    static void TearDownTestSuite() {
        delete server;
        delete small;
        server = small = nullptr;
        fs::remove_all(folder);
    }
    static void write(const std::string& name, const std::string& bytes) {
        std::ofstream(folder / name, std::ios::binary) << bytes;
    }
    static std::string read(const std::string& name) {
        std::ifstream file(folder / name, std::ios::binary);
        std::stringstream bytes;
        bytes << file.rdbuf();
        return bytes.str();
    }
    static HttpAnswer put(const ServerProcess& to, const std::string& file, const std::string& type) {
        return to.curl({"-X", "PUT", "-H", "Content-Type: " + type, "--data-binary", "@" + (folder / file).string(),
                        to.url("/v1/meshes")});
    }
    // The id an answer gives, checked to be an upload's answer.
    static std::string idOf(const HttpAnswer& answer) {
        const json body = json::parse(answer.body, nullptr, false);
        EXPECT_TRUE(body.is_object()) << answer.body;
        EXPECT_EQ(answer.header("content-type"), "application/json") << answer.body;
        return body.is_object() ? body.value("mesh", "") : "";
    }
    static test::DecodedImage imageOf(const HttpAnswer& answer) {
        EXPECT_EQ(answer.status, 200) << answer.body;
        return test::decodeImage(answer.body.data(), answer.body.size(), "png");
    }
    static json problemOf(const HttpAnswer& answer) {
        EXPECT_EQ(answer.header("content-type"), "application/problem+json") << answer.body;
        return json::parse(answer.body, nullptr, false);
    }
    // An unlabelled sample of /metrics (-1: none).
    static double metric(const ServerProcess& of, const std::string& name) {
        std::istringstream lines(of.curl({of.url("/metrics")}).body);
        for (std::string line; std::getline(lines, line);) {
            if (line.rfind(name + " ", 0) == 0) return std::stod(line.substr(name.size() + 1));
        }
        return -1;
    }
    // The cube sent with its scene, as the reference image of the uploads.
    static test::DecodedImage cubeSentWithTheScene() {
        return imageOf(server->curl({"-F", "scene=<" + (folder / "scene.json").string(), "-F",
                                     "cube.glb=@" + (folder / "cube.glb").string(), server->url("/v1/render")}));
    }

    static ServerProcess* server;
    static ServerProcess* small;
    static fs::path folder;
};

ServerProcess* MeshUploadGLTest::server = nullptr;
ServerProcess* MeshUploadGLTest::small = nullptr;
fs::path MeshUploadGLTest::folder;

TEST_F(MeshUploadGLTest, AGlbUploadedOnceIsNamedByItsSha256AndDrawsAsTheFileDoes) {
    write("scene.json", uploadedCubeScene(R"("file": "cube.glb")"));
    const test::DecodedImage sent = cubeSentWithTheScene();
    ASSERT_TRUE(sent.ok);
    ASSERT_GT(litPixelCount(sent), 400) << "a 64×64 view of the cube covers some 900 pixels";

    const HttpAnswer first = put(*server, "cube.glb", "model/gltf-binary");
    ASSERT_EQ(first.status, 201) << first.body;
    const std::string id = idOf(first);
    EXPECT_EQ(id, "sha256:" + sha256Hex(read("cube.glb"))) << "what `sha256sum cube.glb` prints";
    const json answer = json::parse(first.body);
    EXPECT_EQ(answer.value("triangles", 0), 12);
    EXPECT_EQ(answer.value("vertices", 0), 8);
    const HttpAnswer again = put(*server, "cube.glb", "model/gltf-binary");
    EXPECT_EQ(again.status, 200) << "held already: " << again.body;
    EXPECT_EQ(idOf(again), id);

    const test::DecodedImage named = imageOf(server->render(uploadedCubeScene(meshField(id))));
    ASSERT_TRUE(named.ok);
    EXPECT_EQ(named.pixels, sent.pixels) << "the same triangles, the same pixels";
    // Another mesh is another id, and other pixels (not the first one's GPU mesh again).
    const std::string movedId = idOf(put(*server, "moved.glb", "model/gltf-binary"));
    ASSERT_NE(movedId, id);
    const test::DecodedImage moved = imageOf(server->render(uploadedCubeScene(meshField(movedId))));
    ASSERT_TRUE(moved.ok);
    EXPECT_NE(moved.pixels, named.pixels);
    // The scene's material still overrides the file's, as for a "file".
    const test::DecodedImage red =
        imageOf(server->render(uploadedCubeScene(meshField(id) + R"(, "material": {"color": [1, 0, 0]})")));
    ASSERT_TRUE(red.ok);
    EXPECT_NE(red.pixels, named.pixels);
}

TEST_F(MeshUploadGLTest, AnInlineMeshAndAFileSetUploadDrawTheSameCube) {
    write("scene.json", uploadedCubeScene(R"("file": "cube.glb")"));
    const test::DecodedImage sent = cubeSentWithTheScene();
    const HttpAnswer inline_ = put(*server, "cube.json", "application/json");
    ASSERT_EQ(inline_.status, 201) << inline_.body;
    EXPECT_EQ(idOf(inline_), "sha256:" + sha256Hex(read("cube.json")));
    const test::DecodedImage fromJson = imageOf(server->render(uploadedCubeScene(meshField(idOf(inline_)))));
    const std::string object = inlineMesh(test::unitCube()).dump();  // {"indices": …, "normals": …, "positions": …}
    const test::DecodedImage sentInline = imageOf(server->render(uploadedCubeScene(object.substr(1, object.size() - 2))));
    ASSERT_TRUE(fromJson.ok && sentInline.ok);
    EXPECT_EQ(fromJson.pixels, sentInline.pixels) << "uploaded or inline, one mesh";

    // A file set: the id is the SHA-256 of `sha256sum`'s lines for its parts, in name order.
    const HttpAnswer set = server->curl({"-X", "PUT", "-F", "cube.gltf=@" + (folder / "cube.gltf").string(), "-F",
                                         "cube.bin=@" + (folder / "cube.bin").string(), server->url("/v1/meshes")});
    ASSERT_EQ(set.status, 201) << set.body;
    const std::string lines = sha256Hex(read("cube.bin")) + "  cube.bin\n" + sha256Hex(read("cube.gltf")) + "  cube.gltf\n";
    EXPECT_EQ(idOf(set), "sha256:" + sha256Hex(lines));
    const test::DecodedImage fromSet = imageOf(server->render(uploadedCubeScene(meshField(idOf(set)))));
    ASSERT_TRUE(fromSet.ok);
    EXPECT_EQ(fromSet.pixels, sent.pixels);
}

TEST_F(MeshUploadGLTest, AMeshNeverUploadedOrDroppedForRoomIs422UploadIt) {
    const double missesBefore = metric(*small, "phongd_mesh_store_misses_total");
    const HttpAnswer never = small->render(uploadedCubeScene(meshField("sha256:" + std::string(64, '0'))));
    ASSERT_EQ(never.status, 422) << never.body;
    EXPECT_TRUE(hasProblemAt(problemOf(never), "/objects/0/mesh", "unknown mesh, upload it")) << never.body;

    const std::string cube = idOf(put(*small, "cube.glb", "model/gltf-binary"));
    ASSERT_EQ(small->render(uploadedCubeScene(meshField(cube))).status, 200);
    const HttpAnswer second = put(*small, "moved.glb", "model/gltf-binary");
    const std::string moved = idOf(second);
    ASSERT_FALSE(moved.empty()) << second.body;
    EXPECT_EQ(metric(*small, "phongd_mesh_store_entries"), 1) << second.body;
    // --mesh-store-bytes 800 holds one cube: the first was dropped for the second.
    const HttpAnswer dropped = small->render(uploadedCubeScene(meshField(cube)));
    ASSERT_EQ(dropped.status, 422) << dropped.body;
    EXPECT_TRUE(hasProblemAt(problemOf(dropped), "/objects/0/mesh", "unknown mesh, upload it")) << dropped.body;
    EXPECT_EQ(small->render(uploadedCubeScene(meshField(moved))).status, 200);
    EXPECT_EQ(metric(*small, "phongd_mesh_store_evictions_total"), 1);
    EXPECT_EQ(metric(*small, "phongd_mesh_uploads_total"), 2);
    EXPECT_EQ(metric(*small, "phongd_mesh_store_hits_total"), 2);
    EXPECT_EQ(metric(*small, "phongd_mesh_store_misses_total"), missesBefore + 2);
    EXPECT_EQ(metric(*small, "phongd_mesh_store_entries"), 1);
    const double bytes = metric(*small, "phongd_mesh_store_bytes");
    EXPECT_GT(bytes, 300);
    EXPECT_LE(bytes, 800);
    // Uploaded again, it is back.
    EXPECT_EQ(put(*small, "cube.glb", "model/gltf-binary").status, 201);
    EXPECT_EQ(small->render(uploadedCubeScene(meshField(cube))).status, 200);
}

TEST_F(MeshUploadGLTest, ABadUploadIsRefusedStoresNothingAndTheServerGoesOn) {
    const double entries = metric(*server, "phongd_mesh_store_entries");
    HttpAnswer answer = put(*server, "garbage.glb", "model/gltf-binary");
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasProblemAt(problemOf(answer), "", "mesh.glb is a .glb")) << answer.body;

    write("extra.json", R"({"positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "material": {"color": 1}})");
    answer = put(*server, "extra.json", "application/json");
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasProblemAt(problemOf(answer), "/material", "is not a field of an uploaded mesh")) << answer.body;

    write("short.json", R"({"positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 5]})");
    answer = put(*server, "short.json", "application/json");
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasProblemAt(problemOf(answer), "/indices/2", "must be < the vertex count 3")) << answer.body;

    write("malformed.json", R"({"positions": [0, 0)");
    EXPECT_EQ(put(*server, "malformed.json", "application/json").status, 400);
    EXPECT_EQ(put(*server, "cube.glb", "image/png").status, 415);
    answer = server->curl({"-X", "PUT", "-F", "cube.bin=@" + (folder / "cube.bin").string(), server->url("/v1/meshes")});
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasProblemAt(problemOf(answer), "", "one part named as a .gltf, .glb or .obj")) << answer.body;

    // An id that is no id, and an id beside inline triangles.
    answer = server->render(uploadedCubeScene(R"("mesh": "sha256:XYZ")"));
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasProblemAt(problemOf(answer), "/objects/0/mesh", "must be the id of an uploaded mesh")) << answer.body;
    answer = server->render(uploadedCubeScene(meshField("sha256:" + std::string(64, 'a')) + R"(, "positions": [0, 0, 0])"));
    ASSERT_EQ(answer.status, 422) << answer.body;
    EXPECT_TRUE(hasProblemAt(problemOf(answer), "/objects/0/positions", "cannot be combined with mesh")) << answer.body;

    EXPECT_EQ(metric(*server, "phongd_mesh_store_entries"), entries) << "nothing was stored";
    ASSERT_TRUE(server->alive());
    const std::string id = idOf(put(*server, "cube.glb", "model/gltf-binary"));
    const test::DecodedImage image = imageOf(server->render(uploadedCubeScene(meshField(id))));
    ASSERT_TRUE(image.ok);
    EXPECT_GT(litPixelCount(image), 400);
}

}  // namespace
}  // namespace phongd
