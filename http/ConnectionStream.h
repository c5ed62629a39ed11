#pragma once
// One client connection as cpp-httplib reads and writes it, kept for the
// connection's whole life (httplib's own stream lives for one request, and
// its read-ahead with it: a pipelined second request was lost).
//
// Reads: bytes read ahead stay for the next request; each wait is bounded by
// the read timeout and by the request's deadline, so a whole request (head
// and body) has one deadline however slowly its bytes come. Writes: each is
// bounded by the write timeout, and one answer's writes together by a
// deadline of the same length from its first write.
//
// Thread: the connection's own.
#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

namespace phongd {

class ConnectionStream final : public httplib::Stream {
public:
    using Clock = std::chrono::steady_clock;

    ConnectionStream(int fd, int readTimeoutSeconds, int writeTimeoutSeconds);

    // A request begins (its reads must end by deadline) or ends.
    void beginRequest(Clock::time_point start, Clock::time_point deadline);
    void endRequest();
    // The request's reads must end by this too (a render's deadline, which
    // runs from the request's first byte): the earlier deadline holds.
    void limitReadsTo(Clock::time_point deadline);
    // The deadline that passed, if one did, was the one limitReadsTo set.
    bool limitPassed() const { return m_deadlinePassed && m_limited; }
    // Before the connection is closed with bytes of its client still coming
    // (a body not read to its end): its sending side is shut, and what comes
    // is read and dropped until the client closes, for at most `bound`, so
    // that the close sends no reset that could overtake the answer.
    void discardUntilClosed(std::chrono::milliseconds bound);

    // Waits for the first byte of the next request; false at the timeout, at
    // the end of the stream or on an error.
    bool waitForRequest(std::chrono::milliseconds timeout) const;
    bool hasReadAhead() const { return m_offset < m_filled; }
    // Bytes of the client not read yet, here or in the socket.
    bool hasUnread() const;

    bool deadlinePassed() const { return m_deadlinePassed; }
    std::size_t bytesOfRequest() const { return m_requestBytes; }  // handed to httplib since beginRequest
    bool requestLineEnded() const { return m_lineEnded; }        // its first line has its end
    bool writeFailed() const { return m_writeFailed; }
    // The request's head had a line ended by LF alone. httplib would wait for
    // a CR LF that never comes (until the request's deadline); the read fails
    // at the LF instead, and the request is answered 400 at once.
    bool bareLineFeed() const { return m_bareLineFeed; }

    bool is_readable() const override { return hasReadAhead(); }
    bool wait_readable() const override;
    bool wait_writable() const override;
    bool is_peer_alive() const override;
    ssize_t read(char* ptr, size_t size) override;
    ssize_t write(const char* ptr, size_t size) override;
    void get_remote_ip_and_port(std::string& ip, int& port) const override;
    void get_local_ip_and_port(std::string& ip, int& port) const override;
    socket_t socket() const override { return m_fd; }
    time_t duration() const override;

private:
    // Milliseconds to wait from now: the timeout, cut to the deadline if any
    // (cutByDeadline says whether it was).
    // How many of these next bytes to hand over: all of them, or, where the
    // head has a bare LF, those before it (setting m_bareLineFeed).
    std::size_t headBytes(const char* bytes, std::size_t count);
    int waitMs(int timeoutSeconds, const std::optional<Clock::time_point>& deadline, bool& cutByDeadline) const;

    int m_fd;
    int m_readTimeoutSeconds;
    int m_writeTimeoutSeconds;
    // Received into the next bytes (the read-ahead, or a body's caller's
    // buffer); 0 or less as read() answers, with error_ set.
    ssize_t receive(char* into, std::size_t size);

    std::vector<char> m_buffer;  // the read-ahead: m_buffer[m_offset, m_filled) not handed over yet
    std::size_t m_filled = 0;
    std::size_t m_offset = 0;
    Clock::time_point m_start;
    std::optional<Clock::time_point> m_readDeadline;
    std::optional<Clock::time_point> m_writeDeadline;
    mutable bool m_deadlinePassed = false;
    std::size_t m_requestBytes = 0;
    bool m_lineEnded = false;
    bool m_headEnded = false;  // its CR LF CR LF was handed over: the rest is body
    bool m_bareLineFeed = false;
    bool m_limited = false;    // limitReadsTo moved the read deadline earlier
    char m_previous = 0;       // the head's byte before the ones being handed over
    int m_headBreaks = 0;      // CR LF pairs in a row at the end of the head so far
    bool m_writeFailed = false;
};

}  // namespace phongd
