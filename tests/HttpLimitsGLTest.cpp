// The body limit at its edge (--max-body-bytes): a body of exactly the limit
// is read and judged as a scene; one byte more is refused with 413 from its
// Content-Length alone, before any of it is read or a 100 Continue invites it.
#include "ServerProcess.h"
#include "SharedServerTest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace phongd {
namespace {

using test::HttpAnswer;
using test::ServerProcess;

constexpr std::size_t kLimit = 1048576;

// A JSON document of exactly `size` bytes: a scene with an unknown field, so
// that once read it is a 422 at that field, not a render.
std::string documentOf(std::size_t size) {
    const std::string head = R"({"objects": [], "pad": ")", tail = "\"}";
    return head + std::string(size - head.size() - tail.size(), 'x') + tail;
}

std::string headers(std::size_t length, const std::string& extra = "") {
    return "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(length) + "\r\n" + extra + "\r\n";
}

class HttpLimitsGLTest : public test::SharedServerTest<HttpLimitsGLTest> {
public:
    static std::vector<std::string> serverFlags() { return {"--workers", "1", "--max-body-bytes", std::to_string(kLimit)}; }
};

TEST_F(HttpLimitsGLTest, ABodyOfExactlyTheLimitIsRead) {
    const std::string body = documentOf(kLimit);
    // Not half-closed: phongd takes a client that shuts down its sending side
    // for one that has gone (docs/operations.md), and the parse now looks.
    const HttpAnswer answer = server->raw(headers(body.size()) + body, 20000, nullptr, /*halfClose=*/false);
    EXPECT_EQ(answer.status, 422) << answer.body.substr(0, 300);
    EXPECT_NE(answer.body.find("/pad"), std::string::npos) << "the scene was read and judged";
}

TEST_F(HttpLimitsGLTest, OneByteOverTheLimitIs413BeforeAnyOfItIsInvited) {
    // With Expect: 100-continue the client sends nothing until invited: a
    // server that would read it answers 100 first.
    const HttpAnswer answer = server->raw(headers(kLimit + 1, "Expect: 100-continue\r\n"), 5000);
    EXPECT_EQ(answer.status, 413) << answer.body.substr(0, 300);
}

// The limits in force, wherever the service states them: the served OpenAPI
// document and scene schema say --max-width's value, not the file's 4096, and
// /v1/info says it too.
TEST_F(HttpLimitsGLTest, TheServedSchemaStatesTheLimitsInForce) {
    const ServerProcess narrow({"--workers", "1", "--max-width", "100", "--max-lights", "3"});
    const nlohmann::json openapi = nlohmann::json::parse(narrow.curl({narrow.url("/v1/openapi.json")}).body);
    const nlohmann::json& schemas = openapi["components"]["schemas"];
    EXPECT_EQ(schemas["ImageOptions"]["properties"]["width"]["maximum"], 100);
    EXPECT_EQ(schemas["ImageOptions"]["properties"]["height"]["maximum"], 4096);
    EXPECT_EQ(schemas["Scene"]["properties"]["lights"]["maxItems"], 3);
    const nlohmann::json scene = nlohmann::json::parse(narrow.curl({narrow.url("/v1/scene.schema.json")}).body);
    EXPECT_EQ(scene["$defs"]["ImageOptions"]["properties"]["width"]["maximum"], 100);
    const nlohmann::json info = nlohmann::json::parse(narrow.curl({narrow.url("/v1/info")}).body);
    EXPECT_EQ(info["limits"]["max_width"], 100);
    EXPECT_EQ(info["limits"]["max_lights"], 3);
    // And the parser holds to it.
    EXPECT_EQ(narrow.render(R"({"image": {"width": 101, "height": 8}})").status, 422);
}

// The ETag covers the limits that change the image: the same scene from a
// service with another triangle cap is another tag (its plan may differ),
// from one with another width limit the same tag.
TEST_F(HttpLimitsGLTest, TheETagHoldsTheLimitsThatChangeTheImage) {
    const std::string sphere = R"({"image": {"width": 32, "height": 32}, "objects": [{"type": "sphere"}]})";
    const ServerProcess fewerTriangles({"--workers", "1", "--max-triangles", "1000"});
    const ServerProcess narrow({"--workers", "1", "--max-width", "100"});
    const HttpAnswer here = server->render(sphere), capped = fewerTriangles.render(sphere), narrowed = narrow.render(sphere);
    ASSERT_EQ(here.status, 200) << here.body;
    ASSERT_EQ(capped.status, 200) << capped.body;
    ASSERT_EQ(narrowed.status, 200) << narrowed.body;
    ASSERT_FALSE(here.header("etag").empty());
    EXPECT_NE(capped.header("etag"), here.header("etag"));
    EXPECT_EQ(narrowed.header("etag"), here.header("etag"));
}

}  // namespace
}  // namespace phongd
