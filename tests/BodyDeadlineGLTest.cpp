// A request's body is read under its render deadline, which runs from the
// request's first byte: a body still arriving at the deadline is answered 504
// there (not at the longer request timeout, once it has all come); a body
// whose Content-Length is over the limit is refused before any of it is read;
// and a client still sending the rest of its body at the deadline may send it
// and read its answer, instead of meeting a reset, through the real `phongd serve`.
#include "ServerProcess.h"
#include "SharedServerTest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

constexpr std::size_t kBodyLimit = 16 << 20;  // room for a body larger than the sockets' buffers

std::string head(std::size_t length) {
    return "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(length) + "\r\n\r\n";
}

class BodyDeadlineGLTest : public test::SharedServerTest<BodyDeadlineGLTest> {
public:
    // The request timeout (20 s) far past the render deadline (1 s): which of
    // the two ended the read shows in the answer.
    static std::vector<std::string> serverFlags() {
        return {"--workers", "1", "--deadline-ms", "1000", "--request-timeout-ms", "20000",
                "--max-body-bytes", std::to_string(kBodyLimit)};
    }
};

TEST_F(BodyDeadlineGLTest, ABodyStillArrivingAtTheRenderDeadlineIs504) {
    // 100 bytes of a declared 1,000, and then nothing: the client stays (a
    // half-close would be a client that has gone).
    const int fd = server->connectSocket(15000);
    ASSERT_GE(fd, 0);
    const std::string bytes = head(1000) + R"({"objects": [)" + std::string(87, ' ');
    ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL), ssize_t(bytes.size()));
    const std::string received = ServerProcess::readUntilClosed(fd);
    ::close(fd);
    // Before, the read went on to the request timeout: 408 after 20 s (past this socket's 15 s).
    ASSERT_EQ(received.substr(0, 12), "HTTP/1.1 504") << received.substr(0, 300);
    const json problem = json::parse(received.substr(received.find("\r\n\r\n") + 4));
    EXPECT_EQ(problem.value("type", ""), "urn:phongd:problem:deadline");
    EXPECT_NE(problem.value("detail", "").find("its body was still arriving"), std::string::npos) << problem.dump();
    // Nothing else changed: the next request is drawn.
    EXPECT_EQ(server->render(R"({"image": {"width": 8, "height": 8}, "objects": [{"type": "sphere"}]})").status, 200);
}

TEST_F(BodyDeadlineGLTest, ALengthOverTheLimitIsRefusedBeforeTheBodyIsSent) {
    // No Expect: 100-continue, and no body at all, the sending side shut: a
    // server that read the body first would find it cut short (400); the
    // length alone says 413.
    const HttpAnswer answer = server->raw(head(kBodyLimit + 1), 10000);
    EXPECT_EQ(answer.status, 413) << answer.body.substr(0, 300);
}

TEST_F(BodyDeadlineGLTest, AClientStillSendingAtTheDeadlineCanSendTheRestAndReadTheAnswer) {
    const int fd = server->connectSocket(15000);
    ASSERT_GE(fd, 0);
    const std::string bytes = head(9'000'000) + R"({"objects": [)" + std::string(100, ' ');
    ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL), ssize_t(bytes.size()));
    pollfd answered{fd, POLLIN, 0};
    ASSERT_EQ(::poll(&answered, 1, 15000), 1) << "no answer at the deadline";
    // The rest of the body, as a client sends it that writes its whole request
    // before it reads (Python's http.client, say): a server that closed at
    // once would reset the connection under it, and it would never read the 504.
    const std::string rest(8'000'000, ' ');
    std::size_t sent = 0;
    while (sent < rest.size()) {
        const ssize_t n = ::send(fd, rest.data() + sent, rest.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) break;
        sent += std::size_t(n);
    }
    EXPECT_EQ(sent, rest.size()) << "the server reset the connection of a client still sending";
    ::shutdown(fd, SHUT_WR);
    const std::string received = ServerProcess::readUntilClosed(fd);
    ::close(fd);
    EXPECT_EQ(received.substr(0, 12), "HTTP/1.1 504") << received.substr(0, 300);
}

}  // namespace
}  // namespace phongd
