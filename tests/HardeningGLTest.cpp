// What a hostile client sends to the real `phongd serve` and what it gets:
// labels it cannot grow, and the protocol's corners (conditional POSTs,
// expectations, absolute-form targets, bare LFs, NUL bytes) answered as the
// RFCs say, at once, with the next request unaffected.
#include "ServerProcess.h"
#include "SharedServerTest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

const char* const kSmallSphere = R"({"image": {"width": 32, "height": 32}, "objects": [{"type": "sphere"}]})";

// Whether text is well-formed UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing past U+10FFFF), as a scraper requires of an exposition.
bool isUtf8(const std::string& text) {
    for (std::size_t i = 0; i < text.size();) {
        const auto lead = static_cast<unsigned char>(text[i]);
        std::size_t length;
        std::uint32_t code;
        if (lead < 0x80) length = 1, code = lead;
        else if ((lead & 0xE0) == 0xC0) length = 2, code = lead & 0x1F;
        else if ((lead & 0xF0) == 0xE0) length = 3, code = lead & 0x0F;
        else if ((lead & 0xF8) == 0xF0) length = 4, code = lead & 0x07;
        else return false;
        if (i + length > text.size()) return false;
        for (std::size_t k = 1; k < length; ++k) {
            const auto byte = static_cast<unsigned char>(text[i + k]);
            if ((byte & 0xC0) != 0x80) return false;
            code = code << 6 | (byte & 0x3F);
        }
        static constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += length;
    }
    return true;
}

class HardeningGLTest : public test::SharedServerTest<HardeningGLTest> {
public:
    static std::vector<std::string> serverFlags() { return {"--workers", "1"}; }

protected:
    static HttpAnswer post(const std::string& body, const std::vector<std::string>& headers = {}) {
        std::vector<std::string> arguments{"-X", "POST", "-H", "Content-Type: application/json", "--data-binary", body};
        for (const std::string& header : headers) {
            arguments.push_back("-H");
            arguments.push_back(header);
        }
        arguments.push_back(server->url("/v1/render"));
        return server->curl(arguments);
    }
    static void expectHealthy() {
        const HttpAnswer health = server->curl({server->url("/v1/health")});
        EXPECT_EQ(health.status, 200) << health.body;
    }
};

// --- Metrics: a closed set of label values --------------------------------

TEST_F(HardeningGLTest, AThousandBogusMethodsAddOneSeries) {
    // Distinct methods, some of bytes that are not UTF-8, some long.
    for (int i = 0; i < 1000; ++i) {
        std::string method = "FOO" + std::to_string(i);
        if (i % 3 == 1) method += "\xff\xfe";
        if (i % 100 == 7) method += std::string(2000, 'X');
        const HttpAnswer answer = server->raw(method + " /v1/health HTTP/1.1\r\nHost: x\r\n\r\n", 5000);
        ASSERT_EQ(answer.status, 400) << i;
    }
    const HttpAnswer metrics = server->curl({server->url("/metrics")});
    ASSERT_EQ(metrics.status, 200);
    EXPECT_TRUE(isUtf8(metrics.body));
    std::set<std::string> methods;
    std::size_t series = 0;
    std::istringstream lines(metrics.body);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("phongd_http_requests_total{", 0) != 0) continue;
        ++series;
        const std::size_t at = line.find("method=\"");
        ASSERT_NE(at, std::string::npos) << line;
        methods.insert(line.substr(at + 8, line.find('"', at + 8) - at - 8));
        if (line.find("method=\"other\"") != std::string::npos && line.find("status=\"400\"") != std::string::npos) {
            EXPECT_GE(std::stod(line.substr(line.rfind(' ') + 1)), 1000.0) << line;
        }
    }
    EXPECT_EQ(methods.count("other"), 1u);
    for (const std::string& method : methods) {
        EXPECT_TRUE(std::set<std::string>({"GET", "HEAD", "POST", "PUT", "DELETE", "CONNECT", "OPTIONS", "TRACE",
                                           "PATCH", "", "other"})
                        .count(method))
            << method;
    }
    // The bogus requests all fall in one series (route other, method other,
    // status 400); the few others are this suite's own requests.
    EXPECT_LE(series, 12u) << metrics.body;
    expectHealthy();
}

// --- Conditional POSTs ----------------------------------------------------

TEST_F(HardeningGLTest, IfNoneMatchAnyIsRenderedWhenNothingIsHeldAnd412Otherwise) {
    const std::string scene = R"({"image": {"width": 24, "height": 24}, "objects": [{"type": "torus"}]})";
    const HttpAnswer first = post(scene, {"If-None-Match: *"});
    EXPECT_EQ(first.status, 200) << "no image of it is held: the condition holds";
    EXPECT_EQ(first.header("content-type"), "image/png");
    const HttpAnswer second = post(scene, {"If-None-Match: *"});
    EXPECT_EQ(second.status, 412) << second.body;
    EXPECT_EQ(second.header("content-type"), "application/problem+json");
    // A named tag still revalidates as before.
    const HttpAnswer named = post(scene, {"If-None-Match: " + first.header("etag")});
    EXPECT_EQ(named.status, 304);
}

// --- The body's bytes -----------------------------------------------------

TEST_F(HardeningGLTest, ANulByteEndsNoDocument) {
    // On a socket: a NUL byte can't be passed to curl as an argument.
    const std::string body = std::string(R"({"objects":[]})") + std::string(1, '\0') + "junk";
    const HttpAnswer answer = server->raw("POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                          "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
    ASSERT_EQ(answer.status, 400) << answer.body;
    const json problem = json::parse(answer.body);
    EXPECT_EQ(problem.value("byte", -1), 14) << answer.body;  // 0-based: the NUL's own byte
    EXPECT_NE(problem.value("detail", "").find("NUL"), std::string::npos) << answer.body;
    EXPECT_EQ(post(kSmallSphere).status, 200);
}

TEST_F(HardeningGLTest, AnEscapedNulInAKeyStaysInItsPointer) {
    const HttpAnswer answer = post(R"({"objects": [{"type": "sphere", "radi\u0000us": 2}]})");
    ASSERT_EQ(answer.status, 422) << answer.body;
    const json problem = json::parse(answer.body);
    ASSERT_EQ(problem["errors"].size(), 1u) << answer.body;
    EXPECT_EQ(problem["errors"][0]["pointer"].get<std::string>(), std::string("/objects/0/radi\0us", 18));
}

// --- The request's head ---------------------------------------------------

TEST_F(HardeningGLTest, AnExpectationOtherThanContinueIs417) {
    HttpAnswer answer = post(kSmallSphere, {"Expect: 200-ok"});
    EXPECT_EQ(answer.status, 417) << answer.body;
    EXPECT_EQ(answer.header("content-type"), "application/problem+json");
    // 100-continue (in any case) is met as before.
    answer = post(kSmallSphere, {"Expect: 100-Continue"});
    EXPECT_EQ(answer.status, 200) << answer.body;
    answer = post(kSmallSphere, {"Expect: 100-continue"});
    EXPECT_EQ(answer.status, 200) << answer.body;
}

TEST_F(HardeningGLTest, AnAbsoluteFormTargetNamesItsPath) {
    HttpAnswer answer = server->raw("GET http://phongd.example/v1/health HTTP/1.1\r\nHost: other\r\n\r\n");
    EXPECT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.body, R"({"status":"ok"})");
    answer = server->raw("GET HTTP://phongd.example:8080/v1/info?x=1 HTTP/1.1\r\nHost: other\r\n\r\n");
    EXPECT_EQ(answer.status, 200) << answer.body;
    answer = server->raw("GET http://phongd.example HTTP/1.1\r\nHost: other\r\n\r\n");
    EXPECT_EQ(answer.status, 200) << "the authority alone is the root, the playground";
    answer = server->raw("GET http://phongd.example/nothing-here HTTP/1.1\r\nHost: other\r\n\r\n");
    EXPECT_EQ(answer.status, 404);
}

TEST_F(HardeningGLTest, ABareLineFeedIsAnsweredAtOnce) {
    // The server's request timeout is 10 s; each exchange waits at most 3 s
    // (without closing its side, so that only an answer ends it early).
    for (const std::string& request :
         {std::string("GET /v1/health HTTP/1.1\nHost: x\n\n"), std::string("GET /v1/health HTTP/1.1\r\nHost: x\n\n"),
          std::string("GET /v1/health HTTP/1.1\r\nHost: x\r\nAccept: */*\n\r\n")}) {
        const HttpAnswer answer = server->raw(request, 3000, nullptr, false);
        EXPECT_EQ(answer.status, 400) << request;
        EXPECT_EQ(answer.header("content-type"), "application/problem+json") << request;
    }
    expectHealthy();
}

// --- One client address can't take every connection -----------------------

// A socket connected to the server from the loopback address `source`
// (127.0.0.x: each is a client address of its own), with 3 s on its reads.
int connectFrom(const ServerProcess& server, const char* source) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in local{};
    local.sin_family = AF_INET;
    ::inet_pton(AF_INET, source, &local.sin_addr);
    sockaddr_in remote{};
    remote.sin_family = AF_INET;
    remote.sin_port = htons(static_cast<std::uint16_t>(server.port()));
    ::inet_pton(AF_INET, "127.0.0.1", &remote.sin_addr);
    timeval timeout{3, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0 ||
        ::connect(fd, reinterpret_cast<sockaddr*>(&remote), sizeof remote) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

TEST(HardeningPerClientGLTest, OneAddressHoldsItsShareAndTheOthersGetIn) {
    ServerProcess server({"--workers", "1", "--max-connections", "8", "--max-connections-per-client", "4"});
    // 127.0.0.2 opens 6 connections that each begin a request and stall
    // The guard keeps it to 4: past them it closes the address's own oldest
    // idle connection (one whose bytes its thread has not yet seen) or, with
    // none idle, answers the newcomer 503.
    std::vector<int> held;
    int ended = 0;
    for (int i = 0; i < 6; ++i) {
        const int fd = connectFrom(server, "127.0.0.2");
        ASSERT_GE(fd, 0);
        held.push_back(fd);
        ::send(fd, "GET /v1/health HTTP/1.1\r\n", 25, MSG_NOSIGNAL);
    }
    // Two of the six end (closed, or answered 503) at once; an admitted one
    // waits for the rest of its head. Wait for the two, 5 s at most.
    std::vector<pollfd> waiting;
    for (int fd : held) waiting.push_back({fd, POLLIN, 0});
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (ended < 2 && std::chrono::steady_clock::now() < giveUp) {
        if (::poll(waiting.data(), waiting.size(), 100) <= 0) continue;
        for (pollfd& p : waiting) {
            if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char head[13] = {};
            const ssize_t n = ::recv(p.fd, head, 12, 0);
            if (n <= 0 || std::string(head) == "HTTP/1.1 503") ++ended;
            p.fd = -1;  // ended: poll no more
        }
    }
    EXPECT_EQ(ended, 2);
    // 127.0.0.1 holds 3 stalled requests of its own and still gets an answer:
    // the whole bound (8) has room, since 127.0.0.2 could take only 4 of it.
    std::vector<int> mine;
    for (int i = 0; i < 3; ++i) {
        mine.push_back(connectFrom(server, "127.0.0.1"));
        ASSERT_GE(mine.back(), 0);
        ::send(mine.back(), "GET /v1/health HTTP/1.1\r\n", 25, MSG_NOSIGNAL);
    }
    const HttpAnswer health = server.raw("GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n", 5000);
    EXPECT_EQ(health.status, 200) << health.body;
    for (int fd : held) ::close(fd);
    for (int fd : mine) ::close(fd);
}

}  // namespace
}  // namespace phongd
