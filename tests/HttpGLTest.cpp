// The real `phongd serve`, on a free loopback port, driven with curl and raw
// sockets: answers, errors with their pointers, and the attacks that older
// cpp-httplib releases fell to. After every bad request the server must still
// render correctly.
#include "AdmissionPrediction.h"
#include "DecodedImage.h"
#include "MeshFileWriters.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <cmath>
#include <thread>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

// The textbook sphere of the README, docs/textbook-sphere.json.
const std::string kTextbookSphere = [] {
    std::ifstream file(PHONGD_TEXTBOOK_SCENE);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}();

// Orthographic plane, directional light at 60° (see ClosedFormGLTest): every
// pixel is ka·Ia + Il·(kd·cos 60° + ks·cos² 60°) = 0.1 + 0.25 + 0.075 = 0.425.
const char* const kClosedFormPlane = R"({
  "image": {"width": 32, "height": 32%FORMAT%},
  "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 2},
  "ambient": 0.5,
  "lights": [{"type": "directional", "direction": [-0.8660254037844386, 0, -0.5]}],
  "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4,
               "material": {"ka": 0.2, "kd": 0.5, "ks": 0.3, "shininess": 2}}]})";
constexpr double kClosedFormValue = 0.2 * 0.5 + 0.5 * 0.5 + 0.3 * 0.25;

std::string closedFormPlane(const std::string& imageExtra) {
    std::string scene = kClosedFormPlane;
    scene.replace(scene.find("%FORMAT%"), 8, imageExtra);
    return scene;
}

json problemOf(const HttpAnswer& answer) {
    EXPECT_EQ(answer.header("content-type"), "application/problem+json") << answer.body;
    json body = json::parse(answer.body, nullptr, false);
    EXPECT_FALSE(body.is_discarded()) << answer.body;
    if (body.is_discarded()) return json::object();
    EXPECT_EQ(body.value("status", 0), answer.status);
    EXPECT_TRUE(body.contains("title"));
    EXPECT_TRUE(body.contains("type"));
    return body;
}

// Decoded by coreutils' base64, as a client's shell would.
std::string base64Decoded(const std::string& text) {
    char folder[] = "/tmp/phongd-b64-XXXXXX";
    if (!mkdtemp(folder)) return "";
    const std::string in = std::string(folder) + "/in", out = std::string(folder) + "/out";
    std::ofstream(in) << text;
    std::string bytes;
    if (std::system(("base64 -d " + in + " > " + out).c_str()) == 0) {
        std::ifstream file(out, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }
    std::system(("rm -rf " + std::string(folder)).c_str());
    return bytes;
}

bool hasPointer(const json& problem, const std::string& pointer) {
    for (const json& e : problem.value("errors", json::array())) {
        if (e.value("pointer", "") == pointer) return true;
    }
    return false;
}

class HttpApiGLTest : public testing::Test {
protected:
    static void SetUpTestSuite() {
        server = new ServerProcess({"--workers", "2", "--max-body-bytes", "1048576", "--max-triangles", "200000"});
    }
    static void TearDownTestSuite() {
        delete server;
        server = nullptr;
    }

    // The server is up and renders the closed-form scene correctly: what every
    // bad request must leave unchanged.
    static void expectStillRendersCorrectly() {
        ASSERT_TRUE(server->alive());
        const HttpAnswer answer = server->render(closedFormPlane(""));
        ASSERT_EQ(answer.status, 200) << answer.body;
        const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "png");
        ASSERT_TRUE(image.ok);
        EXPECT_NEAR(image.at(16, 16, 0), kClosedFormValue, 1.0 / 255.0);
    }

    static ServerProcess* server;
};

ServerProcess* HttpApiGLTest::server = nullptr;

TEST_F(HttpApiGLTest, RendersTheTextbookSphereAsPng) {
    const HttpAnswer answer = server->render(kTextbookSphere);
    ASSERT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.header("content-type"), "image/png");
    ASSERT_GE(answer.body.size(), 8u);
    EXPECT_EQ(answer.body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "png");
    ASSERT_TRUE(image.ok);
    EXPECT_EQ(image.spec.width, 512);
    EXPECT_EQ(image.spec.height, 512);
    EXPECT_EQ(image.at(0, 0, 0), 0.0f);      // background
    EXPECT_GT(image.at(256, 256, 0), 0.3f);  // the lit sphere
    const std::string timing = answer.header("server-timing");
    for (const char* stage : {"parse;dur=", "render;dur=", "encode;dur="}) {
        EXPECT_NE(timing.find(stage), std::string::npos) << timing;
    }
    EXPECT_FALSE(answer.header("x-request-id").empty());
}

TEST_F(HttpApiGLTest, ClosedFormPixelComesBackExactly) {
    const HttpAnswer answer = server->render(closedFormPlane(""));
    ASSERT_EQ(answer.status, 200) << answer.body;
    const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "png");
    ASSERT_TRUE(image.ok);
    // One 8-bit step: the value is quantised to 1/255 on the way out.
    for (auto [x, row] : {std::pair{0, 0}, {16, 16}, {31, 7}}) {
        EXPECT_NEAR(image.at(x, row, 0), kClosedFormValue, 1.0 / 255.0);
    }
}

TEST_F(HttpApiGLTest, ExrCarriesLinearFloats) {
    const HttpAnswer answer = server->render(closedFormPlane(R"(, "format": "exr")"));
    ASSERT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.header("content-type"), "image/x-exr");
    const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "exr");
    ASSERT_TRUE(image.ok);
    EXPECT_EQ(image.spec.format, OIIO::TypeDesc::FLOAT);
    // Float all the way: far tighter than an 8-bit step (float shader arithmetic).
    EXPECT_NEAR(image.at(16, 16, 0), kClosedFormValue, 1e-5);
}

TEST_F(HttpApiGLTest, Png16CarriesSixteenBits) {
    const HttpAnswer answer = server->render(closedFormPlane(R"(, "format": "png16")"));
    ASSERT_EQ(answer.status, 200) << answer.body;
    const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "png");
    ASSERT_TRUE(image.ok);
    EXPECT_EQ(image.spec.format, OIIO::TypeDesc::UINT16);
    EXPECT_NEAR(image.at(16, 16, 0), kClosedFormValue, 1.0 / 65535.0 + 1e-5);
}

TEST_F(HttpApiGLTest, MalformedJsonIs400WithPosition) {
    const HttpAnswer answer = server->render("{\"objects\": [\n  {\"type\": }]}");
    EXPECT_EQ(answer.status, 400);
    const json problem = problemOf(answer);
    EXPECT_EQ(problem.value("line", 0), 2);
    EXPECT_EQ(problem.value("column", 0), 12);
    EXPECT_TRUE(problem.contains("byte"));
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, InvalidSceneIs422WithEveryPointer) {
    const HttpAnswer answer = server->render(R"({"objects": [{"type": "sphere", "radius": -1}],
        "image": {"width": 0}, "lights": [{"type": "laser"}], "colour": 1})");
    EXPECT_EQ(answer.status, 422);
    const json problem = problemOf(answer);
    EXPECT_TRUE(hasPointer(problem, "/objects/0/radius")) << problem.dump();
    EXPECT_TRUE(hasPointer(problem, "/image/width"));
    EXPECT_TRUE(hasPointer(problem, "/lights/0/type"));
    EXPECT_TRUE(hasPointer(problem, "/colour"));
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, LimitsOfTheRendererAre422WithPointers) {
    const HttpAnswer triangles = server->render(R"({"image": {"width": 8, "height": 8},
        "objects": [{"type": "sphere", "tessellation": 400}]})");
    EXPECT_EQ(triangles.status, 422);
    EXPECT_TRUE(hasPointer(problemOf(triangles), "/objects/0")) << triangles.body;

    const HttpAnswer tooWide = server->render(R"({"image": {"width": 5000}, "objects": []})");
    EXPECT_EQ(tooWide.status, 422);
    EXPECT_TRUE(hasPointer(problemOf(tooWide), "/image/width")) << tooWide.body;
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, WrongContentTypeIs415) {
    const HttpAnswer answer = server->curl({"-X", "POST", "-H", "Content-Type: text/plain", "--data", "{}",
                                            server->url("/v1/render")});
    EXPECT_EQ(answer.status, 415);
    problemOf(answer);
}

TEST_F(HttpApiGLTest, BodyOverTheLimitIs413) {
    const std::string big = R"({"objects": [], "pad": ")" + std::string(2 * 1024 * 1024, 'x') + "\"}";
    const HttpAnswer answer = server->render(big);
    EXPECT_EQ(answer.status, 413);
    problemOf(answer);
    expectStillRendersCorrectly();
}

// Decided from the header: before, the server waited out its read timeout for
// the body it would refuse, then answered 400.
TEST_F(HttpApiGLTest, DeclaredBodyOverTheLimitIs413WithoutReadingIt) {
    const HttpAnswer answer = server->raw("POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                          "Content-Length: 104857600\r\n\r\n{");
    EXPECT_EQ(answer.status, 413);
    problemOf(answer);
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, ExpectContinueIsRefusedForABodyOverTheLimit) {
    const HttpAnswer answer = server->raw("POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                          "Content-Length: 2000000\r\nExpect: 100-continue\r\n\r\n");
    EXPECT_EQ(answer.status, 413) << "no 100 Continue for a body that would be refused";
    problemOf(answer);
    expectStillRendersCorrectly();
}

// Media types are case-insensitive, with optional white space before parameters.
TEST_F(HttpApiGLTest, ContentTypeIsMatchedWithoutCase) {
    const HttpAnswer answer = server->curl({"-X", "POST", "-H", "Content-Type: Application/JSON ; charset=utf-8",
                                            "--data-binary", closedFormPlane(""), server->url("/v1/render")});
    EXPECT_EQ(answer.status, 200) << answer.body;
}

TEST_F(HttpApiGLTest, PostWithoutContentLengthIs411) {
    const HttpAnswer answer = server->raw("POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                          "Connection: close\r\n\r\n");
    EXPECT_EQ(answer.status, 411);
    problemOf(answer);
}

TEST_F(HttpApiGLTest, UnknownRouteIs404Problem) {
    const HttpAnswer answer = server->curl({server->url("/v2/render")});
    EXPECT_EQ(answer.status, 404);
    problemOf(answer);
}

TEST_F(HttpApiGLTest, HealthReadyAndInfo) {
    EXPECT_EQ(server->curl({server->url("/v1/health")}).status, 200);
    EXPECT_EQ(server->curl({server->url("/v1/ready")}).status, 200);
    const HttpAnswer info = server->curl({server->url("/v1/info")});
    ASSERT_EQ(info.status, 200);
    const json body = json::parse(info.body);
    EXPECT_EQ(body.value("name", ""), "phongd");
    EXPECT_FALSE(body.value("backend", "").empty());
    EXPECT_FALSE(body["gl"].value("renderer", "").empty());
    EXPECT_EQ(body["limits"].value("max_body_bytes", 0), 1048576);
    EXPECT_EQ(body["limits"].value("max_triangles", 0), 200000);
    // The limit in force: the configured 8, or fewer where the driver allows fewer.
    const int glMaxSamples = body["gl"].value("max_samples", 0);
    ASSERT_GT(glMaxSamples, 0);
    EXPECT_EQ(body["limits"].value("max_samples", 0), std::min(8, glMaxSamples));
}

TEST_F(HttpApiGLTest, CompareAnswersTheErrorAgainstTheReference) {
    std::string scene = kTextbookSphere;
    scene.insert(scene.rfind('}'), R"(, "render": {"shading": "gouraud", "tessellation": 8})");
    const HttpAnswer answer = server->curl({"-X", "POST", "-H", "Content-Type: application/json", "--data-binary",
                                            scene, server->url("/v1/compare?heatmap=1")});
    ASSERT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.header("content-type"), "application/json");
    const json body = json::parse(answer.body);
    EXPECT_EQ(body.value("method", ""), "gouraud");
    for (const char* part : {"all", "interior"}) {
        const json& m = body[part];
        for (const char* key : {"max_error", "mean_error", "rms_error", "psnr_db", "fraction_over_1_255",
                                "fraction_over_4_255", "worst_pixel", "pixels"}) {
            EXPECT_TRUE(m.contains(key)) << part << "." << key;
        }
    }
    // A level-8 Gouraud sphere loses its highlight: clearly wrong inside, and
    // the interior leaves out the silhouette, so it has fewer pixels.
    EXPECT_GT(body["interior"].value("max_error", 0.0), 0.1);
    EXPECT_LT(body["interior"].value("pixels", 0), body["all"].value("pixels", 0));
    EXPECT_GT(body["time_ms"].value("reference", 0.0), 0.0);
    const std::string png = base64Decoded(body.value("heatmap_png_base64", ""));
    const test::DecodedImage heatmap = test::decodeImage(png.data(), png.size(), "png");
    ASSERT_TRUE(heatmap.ok);
    EXPECT_EQ(heatmap.spec.width, 512);
}

TEST_F(HttpApiGLTest, CompareNeedsAGLMethod) {
    const HttpAnswer answer = server->curl({"-X", "POST", "-H", "Content-Type: application/json", "--data",
                                            R"({"objects": [{"type": "sphere"}], "render": {"shading": "reference"}})",
                                            server->url("/v1/compare")});
    EXPECT_EQ(answer.status, 422);
    EXPECT_TRUE(hasPointer(problemOf(answer), "/render/shading")) << answer.body;
}

TEST_F(HttpApiGLTest, ReferenceIsAMethodOfRenderToo) {
    const HttpAnswer answer = server->render(R"({
        "image": {"width": 32, "height": 32},
        "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 2},
        "ambient": 0.5,
        "lights": [{"type": "directional", "direction": [-0.8660254037844386, 0, -0.5]}],
        "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4,
                     "material": {"ka": 0.2, "kd": 0.5, "ks": 0.3, "shininess": 2}}],
        "render": {"shading": "reference"}})");
    ASSERT_EQ(answer.status, 200) << answer.body;
    const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "png");
    ASSERT_TRUE(image.ok);
    EXPECT_NEAR(image.at(16, 16, 0), kClosedFormValue, 1.0 / 255.0);
}

TEST_F(HttpApiGLTest, SpotAndAreaLightsRenderAndCompare) {
    const std::string scene = R"({"image": {"width": 64, "height": 64},
        "camera": {"position": [0, 3, 3]},
        "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cutoff": 25},
                   {"type": "area", "shape": "disk", "center": [1, 1, 0], "normal": [0, -1, 0], "radius": 0.3,
                    "samples": 32}],
        "objects": [{"type": "plane", "size": 4}]})";
    const HttpAnswer rendered = server->render(scene);
    ASSERT_EQ(rendered.status, 200) << rendered.body;
    const HttpAnswer compared = server->render(scene, "/v1/compare");
    ASSERT_EQ(compared.status, 200) << compared.body;
    EXPECT_LT(json::parse(compared.body)["interior"].value("mean_error", 1.0), 2.0 / 255.0);
    const HttpAnswer bad = server->render(R"({"objects": [], "lights": [{"type": "spot", "cutoff": 120}]})");
    EXPECT_EQ(bad.status, 422);
    EXPECT_TRUE(hasPointer(problemOf(bad), "/lights/0/cutoff")) << bad.body;
}

// A mesh read from a .glb renders and compares like any other; a broken one,
// or an OBJ face past its vertices, is a 422 at the field that holds it.
TEST_F(HttpApiGLTest, MeshFilesRenderCompareAndAreRefusedWithTheirPointer) {
    const std::string glb = test::glbOf(test::gltfModel(test::uvSphere(12)));
    auto sceneOf = [](const std::string& fields) {
        return R"({"image": {"width": 64, "height": 64}, "camera": {"position": [0, 1, 3]},
                   "objects": [{"type": "mesh", )" + fields + R"(}], "render": {"shading": "phong"}})";
    };
    const std::string scene = sceneOf("\"gltf\": \"" + encodeBase64(glb) + "\"");
    const HttpAnswer rendered = server->render(scene);
    ASSERT_EQ(rendered.status, 200) << rendered.body;
    const HttpAnswer compared = server->render(scene, "/v1/compare");
    ASSERT_EQ(compared.status, 200) << compared.body;
    EXPECT_LE(json::parse(compared.body)["interior"].value("max_error", 1.0), 1.0 / 255.0);

    const HttpAnswer truncated = server->render(sceneOf("\"gltf\": \"" + encodeBase64(glb.substr(0, 100)) + "\""));
    EXPECT_EQ(truncated.status, 422);
    EXPECT_TRUE(hasPointer(problemOf(truncated), "/objects/0/gltf")) << truncated.body;
    const HttpAnswer badObj = server->render(sceneOf(R"("obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")"));
    EXPECT_EQ(badObj.status, 422);
    EXPECT_TRUE(hasPointer(problemOf(badObj), "/objects/0/obj")) << badObj.body;
}

// --- Attacks that cpp-httplib 0.11.4 (Debian bookworm) accepted ---

TEST_F(HttpApiGLTest, ChunkedBodyPastTheLimitIsRefusedUnread) {
    std::string request = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                          "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n";
    const std::string chunk(64 * 1024, ' ');
    char size[16];
    std::snprintf(size, sizeof size, "%zx\r\n", chunk.size());
    for (int i = 0; i < 80; ++i) request += size + chunk + "\r\n";  // 5 MiB
    request += "0\r\n\r\n";
    const HttpAnswer answer = server->raw(request);
    EXPECT_EQ(answer.status, 411);
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, ManyRangesDoNotAmplifyTheAnswer) {
    const HttpAnswer plain = server->render(kTextbookSphere);
    ASSERT_EQ(plain.status, 200);
    std::string ranges = "bytes=0-";
    for (int i = 1; i < 500; ++i) ranges += ",0-";
    const std::string scene = kTextbookSphere;
    const std::string request = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                "Range: " + ranges + "\r\nContent-Length: " + std::to_string(scene.size()) +
                                "\r\nConnection: close\r\n\r\n" + scene;
    std::size_t received = 0;
    // Not half-closed: phongd takes that for a client that has gone, and cancels its render.
    const HttpAnswer answer = server->raw(request, 10000, &received, false);
    // 0.11.4 sent the body back 500 times; now overlapping ranges are refused
    // (416) or merged. Either way, no more than the body and its headers.
    EXPECT_NE(answer.status, 0);
    EXPECT_LE(received, plain.body.size() + 4096) << "status " << answer.status;
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, TwentyThousandHeadersAreRefused) {
    std::string request = "GET /v1/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n";
    for (int i = 0; i < 20000; ++i) request += "X-Flood-" + std::to_string(i) + ": 1\r\n";
    request += "\r\n";
    const HttpAnswer answer = server->raw(request);
    EXPECT_NE(answer.status, 200);
    EXPECT_TRUE(answer.status == 0 || answer.status >= 400) << answer.status;
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, ContentLengthWithTransferEncodingIsRefused) {
    const std::string scene = closedFormPlane("");
    const std::string request = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                "Content-Length: " + std::to_string(scene.size()) +
                                "\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n" + scene;
    const HttpAnswer answer = server->raw(request);
    EXPECT_EQ(answer.status, 400);
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, TwoContentLengthsAreRefused) {
    const std::string scene = closedFormPlane("");
    const std::string request = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                "Content-Length: " + std::to_string(scene.size()) +
                                "\r\nContent-Length: 5\r\nConnection: close\r\n\r\n" + scene;
    const HttpAnswer answer = server->raw(request);
    EXPECT_EQ(answer.status, 400);
    expectStillRendersCorrectly();
}

TEST_F(HttpApiGLTest, CompressedBodiesAre415) {
    const HttpAnswer answer = server->curl({"-X", "POST", "-H", "Content-Type: application/json", "-H",
                                            "Content-Encoding: gzip", "--data", "{}", server->url("/v1/render")});
    EXPECT_EQ(answer.status, 415);
    problemOf(answer);
}

TEST_F(HttpApiGLTest, NoInternalTextReachesTheClient) {
    // Every answer of this suite so far went through the same paths; here the
    // ones most likely to leak: a parse error and a renderer limit.
    for (const HttpAnswer& answer : {server->render("{"), server->render(R"({"image": {"width": 8, "height": 8},
                                        "objects": [{"type": "sphere", "tessellation": 400}]})")}) {
        EXPECT_FALSE(answer.hasHeader("exception_what"));
        EXPECT_EQ(answer.body.find("/work"), std::string::npos);
        EXPECT_EQ(answer.body.find(".cpp"), std::string::npos);
        EXPECT_EQ(answer.body.find("json.exception"), std::string::npos) << answer.body;
    }
}

TEST_F(HttpApiGLTest, ClientsCannotSpoofTheirAddress) {
    const std::string request = "GET /v1/health HTTP/1.1\r\nHost: x\r\nREMOTE_ADDR: 6.6.6.6\r\n"
                                "X-Request-Id: spoof-check-1\r\nConnection: close\r\n\r\n";
    EXPECT_EQ(server->raw(request).status, 200);
    const std::string entry = server->logLineWith("\"id\":\"spoof-check-1\"");
    ASSERT_FALSE(entry.empty()) << server->log();
    EXPECT_NE(entry.find("\"peer\":\"127.0.0.1\""), std::string::npos) << entry;
    EXPECT_EQ(entry.find("6.6.6.6"), std::string::npos) << entry;
}

TEST_F(HttpApiGLTest, EveryRequestIsOneStructuredLogLine) {
    server->curl({"-H", "X-Request-Id: log-check-7", server->url("/v1/health")});
    // The line is written once the answer has gone: wait for it (bounded).
    const std::string text = server->logLineWith("\"id\":\"log-check-7\"");
    ASSERT_FALSE(text.empty()) << server->log();
    const json line = json::parse(text);
    EXPECT_EQ(line.value("method", ""), "GET");
    EXPECT_EQ(line.value("path", ""), "/v1/health");
    EXPECT_EQ(line.value("status", 0), 200);
    EXPECT_TRUE(line.contains("bytes"));
    EXPECT_TRUE(line.contains("ms"));
}

// --- Load: 8 clients in parallel, and memory over many requests ---

class HttpConcurrencyGLTest : public testing::Test {};

TEST_F(HttpConcurrencyGLTest, EightClientsGetCorrectImagesOr503) {
    ServerProcess server({"--workers", "2", "--queue", "2"});
    std::atomic<int> ok{0}, busy{0}, wrong{0};
    const auto stop = std::chrono::steady_clock::now() + std::chrono::seconds(4);
    std::vector<std::thread> clients;
    for (int c = 0; c < 8; ++c) {
        clients.emplace_back([&] {
            for (int i = 0; i < 40 && std::chrono::steady_clock::now() < stop; ++i) {
                const HttpAnswer answer = server.render(closedFormPlane(""));
                if (answer.status == 503) {
                    if (answer.header("retry-after").empty()) ++wrong;
                    ++busy;
                    continue;
                }
                const test::DecodedImage image = test::decodeImage(answer.body.data(), answer.body.size(), "png");
                if (answer.status == 200 && image.ok && std::fabs(image.at(16, 16, 0) - kClosedFormValue) <= 1.0 / 255.0) {
                    ++ok;
                } else {
                    ++wrong;
                }
            }
        });
    }
    for (std::thread& t : clients) t.join();
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_GT(ok.load(), 8);
    RecordProperty("rendered", ok.load());
    RecordProperty("busy_503", busy.load());
    EXPECT_TRUE(server.alive());
}

TEST_F(HttpConcurrencyGLTest, ResidentMemoryStopsGrowingAfterWarmUp) {
    ServerProcess server({"--workers", "2"});
    auto burst = [&](int count) {
        for (int i = 0; i < count; ++i) ASSERT_EQ(server.render(kTextbookSphere).status, 200);
    };
    burst(60);
    const long warm = server.residentKiB();
    burst(240);
    const long after = server.residentKiB();
    // A leak of one image per request would add 240 × 1 MiB; allocator noise
    // and thread stacks stay within a few MiB.
    EXPECT_LT(after - warm, 8 * 1024) << "warm " << warm << " KiB, after " << after << " KiB";
}

TEST(HttpDeadlineGLTest, RenderPastTheDeadlineIs504) {
    ServerProcess server({"--workers", "1", "--deadline-ms", "1"});
    const HttpAnswer answer = server.render(kTextbookSphere);
    EXPECT_EQ(answer.status, 504);
    problemOf(answer);
    EXPECT_EQ(server.curl({server.url("/v1/health")}).status, 200);
}

// A reference render longer than the deadline, though not so long that it is
// refused up front, stops at it and frees its thread: the next request, a
// reference render queued for the same single reference thread, has its own
// 1 s deadline, which a thread still ray casting would make it miss (504).
TEST(HttpDeadlineGLTest, ALongReferenceRenderStopsAtTheDeadline) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--deadline-ms", "1000"});
    // 304² pixels × 16² rays on one reference thread: predicted under 3× the
    // deadline (so not refused as hopeless, see the next test), and over 2.5×
    // it, so that it outlasts the deadline on a machine 2.5 times faster than
    // the cost constants say. At 256², predicted 1.8× the deadline, it took
    // about 1.2 s on a quiet machine: a faster one would have met it.
    const std::string slowScene = R"({"image": {"width": 304, "height": 304}, "objects": [{"type": "sphere"}],
        "render": {"shading": "reference", "reference_samples": 16}})";
    ASSERT_TRUE(test::admittedAndOverrunning(slowScene, 1000.0, 2.5));
    const HttpAnswer slow = server.render(slowScene);
    EXPECT_EQ(slow.status, 504);
    problemOf(slow);
    const HttpAnswer next = server.render(R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}],
        "render": {"shading": "reference", "reference_samples": 1}})");
    EXPECT_EQ(next.status, 200) << next.body;
    EXPECT_EQ(server.render(closedFormPlane("")).status, 200);
}

// One that could not finish in several times its deadline is refused before
// any ray is cast: 422 at what makes it costly, the worker free at once.
TEST(HttpDeadlineGLTest, AHopelessSceneIs422AtItsCostliestField) {
    ServerProcess server({"--workers", "1", "--deadline-ms", "1500"});
    // 67 million rays, each hit integrating an area light: many minutes.
    const HttpAnswer hopeless = server.render(R"({"objects": [{"type": "sphere"}], "lights": [{"type": "area"}],
        "render": {"shading": "reference", "reference_samples": 16}})");
    EXPECT_EQ(hopeless.status, 422) << hopeless.body;
    EXPECT_NE(hopeless.body.find("/render/reference_samples"), std::string::npos) << hopeless.body;
    const HttpAnswer next = server.render(closedFormPlane(""));
    EXPECT_EQ(next.status, 200) << next.body;
}

}  // namespace
}  // namespace phongd
