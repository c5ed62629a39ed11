// The body limit at its edge (--max-body-bytes): a body of exactly the limit
// is read and judged as a scene; one byte more is refused with 413 from its
// Content-Length alone, before any of it is read or a 100 Continue invites it.
#include "ServerProcess.h"

#include <gtest/gtest.h>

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

class HttpLimitsGLTest : public testing::Test {
protected:
    static void SetUpTestSuite() { server = new ServerProcess({"--workers", "1", "--max-body-bytes", std::to_string(kLimit)}); }
    static void TearDownTestSuite() {
        delete server;
        server = nullptr;
    }
    static ServerProcess* server;
};

ServerProcess* HttpLimitsGLTest::server = nullptr;

TEST_F(HttpLimitsGLTest, ABodyOfExactlyTheLimitIsRead) {
    const std::string body = documentOf(kLimit);
    const HttpAnswer answer = server->raw(headers(body.size()) + body, 20000);
    EXPECT_EQ(answer.status, 422) << answer.body.substr(0, 300);
    EXPECT_NE(answer.body.find("/pad"), std::string::npos) << "the scene was read and judged";
}

TEST_F(HttpLimitsGLTest, OneByteOverTheLimitIs413BeforeAnyOfItIsInvited) {
    // With Expect: 100-continue the client sends nothing until invited: a
    // server that would read it answers 100 first.
    const HttpAnswer answer = server->raw(headers(kLimit + 1, "Expect: 100-continue\r\n"), 5000);
    EXPECT_EQ(answer.status, 413) << answer.body.substr(0, 300);
}

}  // namespace
}  // namespace phongd
