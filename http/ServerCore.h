#pragma once
// phongd's one hold on cpp-httplib's insides, kept to this file pair and
// pinned by ServerCoreTest.
//
// httplib's Server accepts each connection and hands its socket to its private
// virtual process_and_close_socket(), which serves it on httplib's thread pool
// with its own stream, for one request at a time. phongd serves connections
// itself: ConnectionGuard admits each socket (or refuses it with a 503), the
// connection gets its own thread and one ConnectionStream for its whole life,
// and each request its deadline (docs/operations.md). cpp-httplib (0.41) has
// no public way to do that: no callback is given an accepted socket, the task
// queue's enqueue() is given an opaque task, set_socket_options() sees only
// the listening socket, and a socket accepted elsewhere can't be handed in.
// So ServerCore overrides that private virtual, and calls the protected
// process_request() to serve one request on phongd's stream. Should a new
// cpp-httplib rename either or change its signature, this file fails to
// compile (override); should it stop calling the hook, ServerCoreTest fails.
#include <httplib.h>

#include <cstddef>
#include <functional>
#include <string>

namespace phongd {

// httplib's server with the connections handed to phongd: httplib accepts,
// parses, routes and writes; ConnectionGuard and each connection's own thread
// decide how long a connection and a request may take (docs/operations.md).
class ServerCore final : public httplib::Server {
public:
    std::function<void(int)> onAccepted;  // on the accepting thread; it owns the socket

    // Reads one request from stream, routes it and writes its answer.
    bool processRequest(httplib::Stream& stream, const std::string& remoteAddr, int remotePort,
                        const std::string& localAddr, int localPort, bool closeConnection, bool& connectionClosed);

    // An absolute-form target ("GET http://host/v1/health", as a client sends
    // to a proxy) names the same resource as its path: RFC 9112 §3.2.2 says a
    // server must accept it, and that its authority replaces Host.
    static void originForm(httplib::Request& req);

    // httplib appends a body to req.body as it arrives, a piece at a time:
    // grown as it came, a 1.6 MB inline mesh was copied about twice over on
    // its way in. Its declared Content-Length is reserved before it is read,
    // where it is within maxBodyBytes (one over it is refused unread); a
    // chunked one has no length. A multipart body is received so too, its
    // Content-Type put aside till it is read whole (MultipartBody.h).
    static void reserveDeclaredBody(httplib::Request& req, std::size_t maxBodyBytes);

private:
    // httplib's accept loop hands each accepted socket here (through the task
    // queue below, on the accepting thread itself).
    bool process_and_close_socket(socket_t sock) override;
};

// Runs httplib's per-connection task at once, on the accepting thread: it only
// admits the socket and starts the connection's own thread.
class AcceptingThreadQueue final : public httplib::TaskQueue {
public:
    bool enqueue(std::function<void()> fn) override;
    void shutdown() override {}
};

}  // namespace phongd
