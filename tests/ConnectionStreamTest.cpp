// One connection's stream (ConnectionStream.h) over a socket pair: a body
// read in httplib's large pieces goes straight to the caller's buffer, and
// still stops at its own end and at the request's deadline.
#include "ConnectionStream.h"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

namespace phongd {
namespace {

class ConnectionStreamTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, m_fds), 0); }
    void TearDown() override {
        ::close(m_fds[0]);
        ::close(m_fds[1]);
    }

    // Sends all of bytes from the client's end (the pair's buffer holds them all).
    void send(const std::string& bytes) {
        std::size_t sent = 0;
        while (sent < bytes.size()) {
            const ssize_t n = ::write(m_fds[1], bytes.data() + sent, bytes.size() - sent);
            ASSERT_GT(n, 0);
            sent += std::size_t(n);
        }
    }

    // The head as httplib reads it, a byte at a time, to its blank line.
    static std::string readHead(ConnectionStream& stream) {
        std::string head;
        char byte;
        while (head.size() < 4 || head.compare(head.size() - 4, 4, "\r\n\r\n") != 0) {
            if (stream.read(&byte, 1) != 1) return head;
            head += byte;
        }
        return head;
    }

    // `length` bytes of body, in pieces of at most 16 KiB, as httplib asks for them.
    static std::string readBody(ConnectionStream& stream, std::size_t length) {
        std::string body;
        char piece[16 * 1024];
        while (body.size() < length) {
            const ssize_t n = stream.read(piece, std::min(sizeof piece, length - body.size()));
            if (n <= 0) break;
            body.append(piece, std::size_t(n));
        }
        return body;
    }

    int m_fds[2] = {-1, -1};
};

std::string bodyOf(std::size_t length) {
    std::string body(length, '\0');
    for (std::size_t i = 0; i < length; ++i) body[i] = char('a' + (i * 7) % 26);
    return body;
}

TEST_F(ConnectionStreamTest, ALargeBodyIsReadWholeAndTheNextRequestStays) {
    // Far over the 16 KiB read-ahead: most of it comes by the direct reads.
    const std::string body = bodyOf(300 * 1024 + 5);
    const std::string head = "POST /v1/render HTTP/1.1\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n";
    const std::string next = "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n";
    ConnectionStream stream(m_fds[0], 5, 5);
    const auto now = ConnectionStream::Clock::now();
    stream.beginRequest(now, now + std::chrono::seconds(30));
    // A writer thread: the pair's buffer holds less than all of it.
    const std::string sent = head + body + next;
    std::thread writer([&] { send(sent); });
    EXPECT_EQ(readHead(stream), head);
    EXPECT_EQ(readBody(stream, body.size()), body);
    EXPECT_EQ(stream.bytesOfRequest(), head.size() + body.size());
    stream.endRequest();
    // The next request's bytes were not taken with the body's.
    stream.beginRequest(now, ConnectionStream::Clock::now() + std::chrono::seconds(30));
    EXPECT_EQ(readHead(stream), next);
    writer.join();
}

TEST_F(ConnectionStreamTest, ABodyStillComingIsCutAtTheDeadline) {
    const std::string body = bodyOf(64 * 1024);
    const std::string head = "POST /v1/render HTTP/1.1\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n";
    ConnectionStream stream(m_fds[0], 5, 5);
    const auto now = ConnectionStream::Clock::now();
    stream.beginRequest(now, now + std::chrono::seconds(30));
    send(head);  // the head alone first: the body's bytes come by direct reads
    ASSERT_EQ(readHead(stream), head);
    send(body.substr(0, 32 * 1024));
    char piece[16 * 1024];
    ASSERT_EQ(stream.read(piece, sizeof piece), ssize_t(sizeof piece));
    // The deadline passes with bytes still waiting to be read: they are not
    // taken, as they were not when each read waited first.
    stream.limitReadsTo(ConnectionStream::Clock::now() - std::chrono::milliseconds(1));
    EXPECT_LT(stream.read(piece, sizeof piece), 0);
    EXPECT_TRUE(stream.deadlinePassed());
    EXPECT_TRUE(stream.limitPassed());
}

}  // namespace
}  // namespace phongd
