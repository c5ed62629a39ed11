#include "ConnectionStream.h"

#include "SocketAddress.h"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace phongd {

namespace {

constexpr std::size_t kReadAhead = 16 * 1024;
// A read of at least this many bytes, of a body, with nothing read ahead, is
// received into the caller's buffer (httplib asks for a body 16 KiB at a
// time, for a head's line one byte at a time).
constexpr std::size_t kDirectRead = 4 * 1024;

// poll() for one event, again after a signal; > 0 ready, 0 timeout, < 0 error.
int pollFor(int fd, short events, int timeoutMs) {
    pollfd p{fd, events, 0};
    for (;;) {
        const int n = ::poll(&p, 1, timeoutMs);
        if (n < 0 && errno == EINTR) continue;
        return n;
    }
}

}  // namespace

ConnectionStream::ConnectionStream(int fd, int readTimeoutSeconds, int writeTimeoutSeconds)
    : m_fd(fd), m_readTimeoutSeconds(readTimeoutSeconds), m_writeTimeoutSeconds(writeTimeoutSeconds) {
}

void ConnectionStream::beginRequest(Clock::time_point start, Clock::time_point deadline) {
    m_start = start;
    m_readDeadline = deadline;
    m_writeDeadline.reset();
    m_deadlinePassed = false;
    m_requestBytes = 0;
    m_lineEnded = false;
    m_headEnded = false;
    m_bareLineFeed = false;
    m_limited = false;
    m_previous = 0;
    m_headBreaks = 0;
}

void ConnectionStream::limitReadsTo(Clock::time_point deadline) {
    if (m_readDeadline && deadline >= *m_readDeadline) return;
    m_readDeadline = deadline;
    m_limited = true;
}

void ConnectionStream::discardUntilClosed(std::chrono::milliseconds bound) {
    m_filled = 0;
    m_offset = 0;
    ::shutdown(m_fd, SHUT_WR);
    const Clock::time_point end = Clock::now() + bound;
    char scrap[64 * 1024];
    for (;;) {
        const auto left = std::chrono::ceil<std::chrono::milliseconds>(end - Clock::now()).count();
        if (left <= 0 || pollFor(m_fd, POLLIN, static_cast<int>(left)) <= 0) return;
        const ssize_t n = ::recv(m_fd, scrap, sizeof scrap, MSG_DONTWAIT);
        if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK)) return;
    }
}

void ConnectionStream::endRequest() {
    m_readDeadline.reset();
    m_writeDeadline.reset();
}

int ConnectionStream::waitMs(int timeoutSeconds, const std::optional<Clock::time_point>& deadline,
                             bool& cutByDeadline) const {
    long long ms = timeoutSeconds * 1000LL;
    cutByDeadline = false;
    if (deadline) {
        // Rounded up, so that a wait cut by the deadline does not end just before it.
        const auto left = std::chrono::ceil<std::chrono::milliseconds>(*deadline - Clock::now()).count();
        if (left < ms) {
            ms = std::max<long long>(left, 0);
            cutByDeadline = true;
        }
    }
    return static_cast<int>(ms);
}

bool ConnectionStream::waitForRequest(std::chrono::milliseconds timeout) const {
    if (hasReadAhead()) return true;
    if (pollFor(m_fd, POLLIN, static_cast<int>(timeout.count())) <= 0) return false;
    // Readable: a request's bytes, or the end (a peek of 0) of a closed connection.
    char byte;
    return ::recv(m_fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT) > 0;
}

bool ConnectionStream::hasUnread() const {
    char byte;
    return hasReadAhead() || ::recv(m_fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT) > 0;
}

bool ConnectionStream::wait_readable() const {
    if (hasReadAhead()) return true;
    bool cutByDeadline = false;
    const int ms = waitMs(m_readTimeoutSeconds, m_readDeadline, cutByDeadline);
    const int n = ms > 0 ? pollFor(m_fd, POLLIN, ms) : 0;
    // A wait the deadline cut short, and nothing came: the request is out of time.
    if (n == 0 && cutByDeadline) m_deadlinePassed = true;
    return n > 0;
}

bool ConnectionStream::wait_writable() const {
    if (m_writeDeadline && Clock::now() >= *m_writeDeadline) return false;
    bool cutByDeadline = false;
    return pollFor(m_fd, POLLOUT, waitMs(m_writeTimeoutSeconds, m_writeDeadline, cutByDeadline)) > 0;
}

bool ConnectionStream::is_peer_alive() const {
    char byte;
    const ssize_t n = ::recv(m_fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
    return n > 0 || (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK));
}

ssize_t ConnectionStream::receive(char* into, std::size_t size) {
    // The deadline holds whether or not bytes are waiting: a client that
    // keeps sending is cut at it as one that stops.
    if (m_readDeadline && Clock::now() >= *m_readDeadline) {
        m_deadlinePassed = true;
        error_ = httplib::Error::Timeout;
        return -1;
    }
    // Bytes that are there already are taken without a poll first: a large
    // body comes in many pieces, and each wait was a system call more.
    for (;;) {
        const ssize_t n = ::recv(m_fd, into, size, MSG_DONTWAIT);
        if (n > 0) return n;
        if (n == 0) {
            error_ = httplib::Error::ConnectionClosed;
            return 0;
        }
        if (errno == EINTR) continue;
        if (errno != EAGAIN && errno != EWOULDBLOCK) {
            error_ = httplib::Error::Read;
            return -1;
        }
        if (!wait_readable()) {
            error_ = httplib::Error::Timeout;
            return -1;
        }
    }
}

ssize_t ConnectionStream::read(char* ptr, size_t size) {
    if (m_bareLineFeed) {
        error_ = httplib::Error::Read;
        return -1;
    }
    if (!hasReadAhead() && m_headEnded && size >= kDirectRead) {
        // A body's bytes, asked for in large pieces: received straight into
        // the caller's buffer, not into the read-ahead and copied again.
        const ssize_t n = receive(ptr, size);
        if (n <= 0) return n;
        m_requestBytes += static_cast<std::size_t>(n);
        return n;
    }
    if (!hasReadAhead()) {
        // Only grown, never shrunk to what came: each resize back up zero-filled it.
        if (m_buffer.size() < kReadAhead) m_buffer.resize(kReadAhead);
        const ssize_t n = receive(m_buffer.data(), kReadAhead);
        m_filled = n > 0 ? static_cast<std::size_t>(n) : 0;
        m_offset = 0;
        if (n <= 0) return n;
    }
    std::size_t count = std::min(size, m_filled - m_offset);
    count = headBytes(m_buffer.data() + m_offset, count);
    if (count == 0) {
        error_ = httplib::Error::Read;
        return -1;
    }
    std::memcpy(ptr, m_buffer.data() + m_offset, count);
    m_offset += count;
    if (!m_lineEnded && std::memchr(ptr, '\n', count)) m_lineEnded = true;
    m_requestBytes += count;
    return static_cast<ssize_t>(count);
}

std::size_t ConnectionStream::headBytes(const char* bytes, std::size_t count) {
    for (std::size_t i = 0; i < count && !m_headEnded; ++i) {
        const char c = bytes[i];
        if (c == '\n') {
            if (m_previous != '\r') {
                m_bareLineFeed = true;
                return i;  // the bytes before the LF, then the failure
            }
            // The blank line that ends the head (one CR LF after another).
            if (++m_headBreaks == 2) m_headEnded = true;
        } else if (c != '\r') {
            m_headBreaks = 0;
        }
        m_previous = c;
    }
    return count;
}

ssize_t ConnectionStream::write(const char* ptr, size_t size) {
    if (!m_writeDeadline) m_writeDeadline = Clock::now() + std::chrono::seconds(m_writeTimeoutSeconds);
    if (!wait_writable()) {
        m_writeFailed = true;
        return -1;
    }
    ssize_t n;
    do {
        n = ::send(m_fd, ptr, size, MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    if (n < 0) m_writeFailed = true;
    return n;
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const {
    peerAddress(m_fd, ip, port);
}

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
    localAddress(m_fd, ip, port);
}

time_t ConnectionStream::duration() const {
    return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - m_start).count();
}

}  // namespace phongd
