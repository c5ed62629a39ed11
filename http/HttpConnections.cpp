// The connection layer: each accepted socket admitted (or refused with a 503)
// and served on its own thread, one request after another, under the
// connection's and each request's timeouts (docs/operations.md).
#include "HttpProblem.h"
#include "HttpServiceImpl.h"
#include "Log.h"
#include "SocketAddress.h"

#include <sys/socket.h>
#include <unistd.h>

#include <system_error>
#include <thread>

namespace phongd {

void HttpService::Impl::refuse(int fd, const Problem& p, const char* reason) {
    const std::string body = p.toJson();
    const std::string text = "HTTP/1.1 503 Service Unavailable\r\nContent-Type: " + std::string(kProblemContentType) +
                             "\r\nRetry-After: 1\r\nContent-Length: " + std::to_string(body.size()) +
                             "\r\nConnection: close\r\n\r\n" + body;
    // A fresh socket's send buffer takes this at once; never wait on this thread.
    const ssize_t sent = ::send(fd, text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    ::shutdown(fd, SHUT_WR);
    // What the client already sent is read away, so that the close sends no
    // reset that could overtake the answer.
    char scrap[4096];
    for (int i = 0; i < 16 && ::recv(fd, scrap, sizeof scrap, MSG_DONTWAIT) > 0; ++i) {
    }
    ::close(fd);
    metrics.countAnswer("other", "", 503);  // refused before its request was read
    metrics.countRejection("other", reason);
    logEvent(LogLevel::Warning, {{"msg", "request"}, {"method", nullptr}, {"path", nullptr}, {"status", 503},
                                 {"bytes", body.size()}, {"ms", 0.0}, {"sent", sent == ssize_t(text.size())},
                                 {"detail", p.detail}});
}

void HttpService::Impl::accepted(int fd) {
    const SteadyClock::time_point acceptedAt = SteadyClock::now();
    ConnectionGuard::Id id;
    std::string peer;
    int peerPort = 0;
    peerAddress(fd, peer, peerPort);
    if (!connections.admit(fd, peer, id)) {
        refuse(fd, problem(503, "the service has no room for another connection", "urn:phongd:problem:busy"),
               RejectReason::kConnections);
        return;
    }
    try {
        std::thread([this, fd, id, acceptedAt] { serveConnection(fd, id, acceptedAt); }).detach();
    } catch (const std::system_error&) {
        connections.release(id);
        refuse(fd, problem(503, "the service could not start a thread for the connection", "urn:phongd:problem:busy"),
               RejectReason::kThreads);
    }
}

void HttpService::Impl::serveConnection(int fd, ConnectionGuard::Id id, SteadyClock::time_point acceptedAt) {
    ConnectionStream stream(fd, config.readTimeoutSeconds, config.writeTimeoutSeconds);
    std::string remoteAddr, localAddr;
    int remotePort = 0, localPort = 0;
    stream.get_remote_ip_and_port(remoteAddr, remotePort);
    stream.get_local_ip_and_port(localAddr, localPort);
    const auto requestTimeout = std::chrono::milliseconds(config.requestTimeoutMs);
    for (int served = 0;; ++served) {
        // Idle: the first request may take the request timeout to begin, each
        // later one the keep-alive timeout. Pipelined bytes need no wait.
        const auto idleTimeout = served == 0 ? requestTimeout : std::chrono::milliseconds(config.keepAliveTimeoutSeconds * 1000);
        if (!stream.waitForRequest(idleTimeout)) break;
        if (!connections.setBusy(id)) break;
        RequestRecord record;
        record.start = served == 0 ? acceptedAt : SteadyClock::now();
        record.stream = &stream;
        t_request = &record;
        stream.beginRequest(record.start, record.start + requestTimeout);
        const bool closeAfter = served + 1 >= config.keepAliveMaxRequests || connections.draining();
        bool connectionClosed = false;
        const bool sent =
            server.processRequest(stream, remoteAddr, remotePort, localAddr, localPort, closeAfter, connectionClosed);
        stream.endRequest();
        t_request = nullptr;
        finishRequest(record, stream, sent, remoteAddr);
        bodyBytesInFlight -= record.bodyBytes;
        // After a bare LF the bytes left can't be framed: no next request.
        if (!sent || connectionClosed || closeAfter || record.closes || !record.line || stream.bareLineFeed()) break;
        connections.setIdle(id);
    }
    // A body left unread (past its deadline, or refused by its length) is
    // still coming: read away, for a bounded time, so that the answer arrives.
    if (stream.deadlinePassed() || stream.hasUnread()) stream.discardUntilClosed(kDiscardBeforeClose);
    connections.release(id);
    ::shutdown(fd, SHUT_RDWR);
    ::close(fd);
}

}  // namespace phongd
