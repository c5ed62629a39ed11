// The service's contract beyond one render: validators and the image cache,
// methods (405 with Allow, HEAD, OPTIONS), CORS, the served OpenAPI document
// and scene schema, and refusals that name what to fix. The real server,
// driven with curl.
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

const char* const kScene = R"({"image": {"width": 48, "height": 48},
  "objects": [{"type": "sphere", "material": {"color": [0.8, 0.3, 0.2]}}]})";
// The same scene, spelt differently: members reordered, white space changed.
const char* const kSameSceneRespelt =
    R"({ "objects":[ {"material":{"color":[0.8,0.3,0.2]},"type":"sphere"} ],"image":{"height":48,"width":48} })";
// A different scene.
const char* const kOtherScene = R"({"image": {"width": 48, "height": 48},
  "objects": [{"type": "sphere", "material": {"color": [0.2, 0.3, 0.8]}}]})";

class HttpContractGLTest : public testing::Test {
protected:
    static void SetUpTestSuite() {
        server = new ServerProcess({"--workers", "1", "--cors-origin", "https://app.example,https://other.example"});
    }
    static void TearDownTestSuite() {
        delete server;
        server = nullptr;
    }
    static json info() { return json::parse(server->curl({server->url("/v1/info")}).body); }
    static HttpAnswer post(const std::string& scene, const std::vector<std::string>& headers = {}) {
        std::vector<std::string> arguments{"-X", "POST", "-H", "Content-Type: application/json", "--data-binary", scene};
        for (const std::string& header : headers) {
            arguments.push_back("-H");
            arguments.push_back(header);
        }
        arguments.push_back(server->url("/v1/render"));
        return server->curl(arguments);
    }
    static ServerProcess* server;
};

ServerProcess* HttpContractGLTest::server = nullptr;

TEST_F(HttpContractGLTest, TheSameSceneHasOneStrongETagAndIsRenderedOnce) {
    const json before = info()["cache"];
    const HttpAnswer first = post(kScene);
    ASSERT_EQ(first.status, 200) << first.body;
    const std::string etag = first.header("etag");
    ASSERT_EQ(etag.size(), 34u) << etag;  // a quoted 128-bit hex tag, not weak
    EXPECT_EQ(etag.front(), '"');
    EXPECT_EQ(first.header("cache-control"), "no-cache");

    const HttpAnswer second = post(kSameSceneRespelt);
    ASSERT_EQ(second.status, 200);
    EXPECT_EQ(second.header("etag"), etag) << "white space and member order changed the tag";
    EXPECT_EQ(second.body, first.body);
    EXPECT_NE(second.header("server-timing").find("cache;desc=\"hit\""), std::string::npos)
        << second.header("server-timing");
    EXPECT_EQ(second.header("server-timing").find("render;dur="), std::string::npos) << "a hit was rendered again";
    EXPECT_EQ(second.header("phongd-plan"), first.header("phongd-plan"));

    const HttpAnswer other = post(kOtherScene);
    ASSERT_EQ(other.status, 200);
    EXPECT_NE(other.header("etag"), etag);
    EXPECT_NE(other.body, first.body);

    const json after = info()["cache"];
    EXPECT_EQ(after.value("hits", 0) - before.value("hits", 0), 1);
    EXPECT_EQ(after.value("misses", 0) - before.value("misses", 0), 2);
    EXPECT_GT(after.value("bytes", 0), before.value("bytes", 0));
}

// An octahedron as an inline mesh, its six vertices at ±size on each axis
// (18 positions and 24 indices: arrays long enough to be read as packed
// numbers, not as JSON values).
std::string octahedronScene(double size) {
    const std::string s = std::to_string(size), m = "-" + s;
    const std::string positions = s + ",0,0, " + m + ",0,0, 0," + s + ",0, 0," + m + ",0, 0,0," + s + ", 0,0," + m;
    return R"({"image": {"width": 48, "height": 48}, "camera": {"position": [0, 1, 4]},
        "objects": [{"type": "mesh", "positions": [)" + positions +
           R"(], "indices": [0,2,4, 2,1,4, 1,3,4, 3,0,4, 2,0,5, 1,2,5, 3,1,5, 0,3,5]}]})";
}

// Two meshes of the same size whose numbers differ are two scenes: two tags,
// two renders, two cache entries; the first sent again is the first's.
TEST_F(HttpContractGLTest, MeshesOfOneSizeWithOtherNumbersHaveOtherETags) {
    const json before = info()["cache"];
    const HttpAnswer small = post(octahedronScene(0.6));
    const HttpAnswer large = post(octahedronScene(0.9));
    ASSERT_EQ(small.status, 200) << small.body;
    ASSERT_EQ(large.status, 200) << large.body;
    EXPECT_NE(small.header("etag"), large.header("etag"));
    EXPECT_NE(small.body, large.body);
    EXPECT_EQ(large.header("server-timing").find("cache;desc=\"hit\""), std::string::npos)
        << "the larger mesh was answered with the smaller's image";

    const HttpAnswer again = post(octahedronScene(0.6));
    ASSERT_EQ(again.status, 200);
    EXPECT_EQ(again.header("etag"), small.header("etag"));
    EXPECT_EQ(again.body, small.body);
    const json after = info()["cache"];
    EXPECT_EQ(after.value("misses", 0) - before.value("misses", 0), 2);
    EXPECT_EQ(after.value("hits", 0) - before.value("hits", 0), 1);
}

TEST_F(HttpContractGLTest, IfNoneMatchIs304WithoutABody) {
    const std::string etag = post(kScene).header("etag");
    ASSERT_FALSE(etag.empty());
    const HttpAnswer again = post(kScene, {"If-None-Match: " + etag});
    EXPECT_EQ(again.status, 304);
    EXPECT_TRUE(again.body.empty());
    EXPECT_EQ(again.header("etag"), etag);
    EXPECT_NE(again.header("server-timing").find("not-modified"), std::string::npos);
    // Weak comparison and lists (RFC 9110 §13.1.2); "*" on a POST whose image
    // is held is a false condition, 412 (HardeningGLTest has the whole of it).
    EXPECT_EQ(post(kScene, {"If-None-Match: \"abc\", W/" + etag}).status, 304);
    EXPECT_EQ(post(kScene, {"If-None-Match: *"}).status, 412);
    // Another scene's tag does not match.
    EXPECT_EQ(post(kOtherScene, {"If-None-Match: " + etag}).status, 200);
}

TEST_F(HttpContractGLTest, AnInvalidSceneCarriesNoValidator) {
    const HttpAnswer answer = post(R"({"objects": [{"type": "sphere", "radius": -1}]})");
    EXPECT_EQ(answer.status, 422);
    EXPECT_FALSE(answer.hasHeader("etag"));
}

TEST_F(HttpContractGLTest, WrongMethodIs405WithAllow) {
    for (const auto& [path, method, allow] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"/v1/render", "GET", "POST, OPTIONS"},
             {"/v1/compare", "PUT", "POST, OPTIONS"},
             {"/v1/health", "POST", "GET, HEAD, OPTIONS"},
             {"/v1/info", "DELETE", "GET, HEAD, OPTIONS"},
             {"/v1/openapi.json", "PATCH", "GET, HEAD, OPTIONS"}}) {
        const HttpAnswer answer = server->curl({"-X", method, server->url(path)});
        EXPECT_EQ(answer.status, 405) << method << " " << path;
        EXPECT_EQ(answer.header("allow"), allow) << path;
        EXPECT_EQ(answer.header("content-type"), "application/problem+json");
    }
    // An unknown route is still 404.
    EXPECT_EQ(server->curl({server->url("/v1/nothing")}).status, 404);
}

TEST_F(HttpContractGLTest, HeadWhereGetIs) {
    for (const std::string path : {"/v1/health", "/v1/ready", "/v1/info", "/v1/openapi.json", "/v1/scene.schema.json"}) {
        // On a raw socket: the answer must end with its headers, whatever Content-Length says.
        const std::string answer =
            server->exchange("HEAD " + path + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
        EXPECT_EQ(answer.rfind("HTTP/1.1 200", 0), 0u) << path << ": " << answer;
        const std::size_t end = answer.find("\r\n\r\n");
        ASSERT_NE(end, std::string::npos) << answer;
        EXPECT_EQ(end + 4, answer.size()) << path << ": a body after the headers";
        const std::string type = server->curl({server->url(path)}).header("content-type");
        EXPECT_NE(answer.find("Content-Type: " + type + "\r\n"), std::string::npos) << path << ": " << answer;
    }
}

TEST_F(HttpContractGLTest, OptionsAnswersAllow) {
    const HttpAnswer answer = server->curl({"-X", "OPTIONS", server->url("/v1/render")});
    EXPECT_EQ(answer.status, 204);
    EXPECT_EQ(answer.header("allow"), "POST, OPTIONS");
    EXPECT_FALSE(answer.hasHeader("access-control-allow-origin")) << "no Origin, no CORS";
}

TEST_F(HttpContractGLTest, CorsPreflightAndAnswerForAConfiguredOrigin) {
    const HttpAnswer preflight =
        server->curl({"-X", "OPTIONS", "-H", "Origin: https://app.example", "-H", "Access-Control-Request-Method: POST",
                      "-H", "Access-Control-Request-Headers: content-type", server->url("/v1/render")});
    EXPECT_EQ(preflight.status, 204);
    EXPECT_EQ(preflight.header("access-control-allow-origin"), "https://app.example");
    EXPECT_EQ(preflight.header("access-control-allow-methods"), "POST, OPTIONS");
    EXPECT_NE(preflight.header("access-control-allow-headers").find("Content-Type"), std::string::npos);
    EXPECT_EQ(preflight.header("vary"), "Origin");

    const HttpAnswer answer = post(kScene, {"Origin: https://other.example"});
    EXPECT_EQ(answer.status, 200);
    EXPECT_EQ(answer.header("access-control-allow-origin"), "https://other.example");
    EXPECT_NE(answer.header("access-control-expose-headers").find("Server-Timing"), std::string::npos);
    EXPECT_NE(answer.header("access-control-expose-headers").find("ETag"), std::string::npos);
}

TEST_F(HttpContractGLTest, CorsRefusesAnOriginNotConfigured) {
    const HttpAnswer preflight =
        server->curl({"-X", "OPTIONS", "-H", "Origin: https://evil.example", "-H", "Access-Control-Request-Method: POST",
                      server->url("/v1/render")});
    EXPECT_FALSE(preflight.hasHeader("access-control-allow-origin"));
    EXPECT_FALSE(preflight.hasHeader("access-control-allow-methods"));
    const HttpAnswer answer = post(kScene, {"Origin: https://evil.example"});
    EXPECT_FALSE(answer.hasHeader("access-control-allow-origin"));
}

TEST_F(HttpContractGLTest, ServesTheOpenApiDocumentAndTheSceneSchema) {
    const HttpAnswer document = server->curl({server->url("/v1/openapi.json")});
    ASSERT_EQ(document.status, 200);
    std::ifstream file(PHONGD_OPENAPI_DOCUMENT);
    const std::string kept((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    EXPECT_EQ(document.body, kept) << "the served document is not api/openapi.json";
    const json openapi = json::parse(document.body);
    EXPECT_EQ(openapi.value("openapi", "").substr(0, 3), "3.1");

    const HttpAnswer schema = server->curl({server->url("/v1/scene.schema.json")});
    ASSERT_EQ(schema.status, 200);
    EXPECT_EQ(schema.header("content-type"), "application/schema+json");
    const json body = json::parse(schema.body);
    EXPECT_EQ(body.value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
    EXPECT_EQ(body.value("$ref", ""), "#/$defs/Scene");
    EXPECT_EQ(body["$defs"]["Scene"], [&] {
        json scene = openapi["components"]["schemas"]["Scene"];
        // The served schema's references point into $defs.
        std::string text = scene.dump();
        for (std::size_t at; (at = text.find("#/components/schemas/")) != std::string::npos;) {
            text.replace(at, 21, "#/$defs/");
        }
        return json::parse(text);
    }());
    EXPECT_EQ(schema.body.find("#/components/schemas/"), std::string::npos);
}

TEST_F(HttpContractGLTest, ADuplicateKeyIsRefusedAtItsPointer) {
    const HttpAnswer answer =
        post(R"({"objects": [{"type": "sphere", "radius": 1, "radius": 2}]})");
    ASSERT_EQ(answer.status, 422) << answer.body;
    const json problem = json::parse(answer.body);
    ASSERT_FALSE(problem["errors"].empty());
    EXPECT_EQ(problem["errors"][0].value("pointer", ""), "/objects/0/radius");
    EXPECT_NE(problem["errors"][0].value("detail", "").find("twice"), std::string::npos);
}

TEST_F(HttpContractGLTest, TooManySamplesNamesTheDriversLimit) {
    const int driverMax = info()["gl"].value("max_samples", 0);
    ASSERT_GT(driverMax, 0);
    if (driverMax >= 8) GTEST_SKIP() << "this driver draws 8 samples: no limit below the scene's range to name";
    const HttpAnswer answer = post(R"({"image": {"width": 16, "height": 16, "samples": 8},
        "objects": [{"type": "sphere"}]})");
    ASSERT_EQ(answer.status, 422) << answer.body;
    const json error = json::parse(answer.body)["errors"][0];
    EXPECT_EQ(error.value("pointer", ""), "/image/samples");
    EXPECT_NE(error.value("detail", "").find("at most " + std::to_string(driverMax)), std::string::npos)
        << error.dump();
    EXPECT_NE(error.value("detail", "").find("GL_MAX_SAMPLES"), std::string::npos) << error.dump();
}

}  // namespace
}  // namespace phongd
