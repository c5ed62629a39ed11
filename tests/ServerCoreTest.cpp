// ServerCore (http/ServerCore.h), phongd's hold on cpp-httplib's insides,
// pinned: httplib still hands each accepted socket to the overridden private
// virtual, on the accepting thread through the task queue, and the protected
// process_request() still serves one request on phongd's own stream, with the
// request's target read in absolute form. A cpp-httplib that renames or
// reshapes either fails to compile ServerCore.cpp; one that stops calling the
// hook fails here.
#include "ConnectionStream.h"
#include "MultipartBody.h"
#include "ServerCore.h"

#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>

namespace phongd {
namespace {

// What the server at port answers to request, read until it closes; each read
// waits at most 10 s.
std::string exchange(int port, const std::string& request) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    timeval timeout{10, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string answer;
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0 &&
        ::send(fd, request.data(), request.size(), MSG_NOSIGNAL) == ssize_t(request.size())) {
        char buffer[4096];
        for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) answer.append(buffer, std::size_t(n));
    }
    ::close(fd);
    return answer;
}

TEST(ServerCoreTest, AnAcceptedSocketComesToTheHookAndIsServedOnPhongdsStream) {
    ServerCore server;
    server.new_task_queue = [] { return new AcceptingThreadQueue(); };
    server.Get("/ping", [](const httplib::Request& req, httplib::Response& res) {
        res.set_content("host=" + req.get_header_value("Host"), "text/plain");
    });
    // Guarded: should a new httplib call the hook on another thread, the
    // test must still fail cleanly.
    std::mutex mutex;
    int accepted = 0;
    std::thread::id acceptedOn;
    std::thread connection;
    server.onAccepted = [&](int fd) {
        const std::lock_guard<std::mutex> lock(mutex);
        ++accepted;
        acceptedOn = std::this_thread::get_id();
        connection = std::thread([&server, fd] {
            ConnectionStream stream(fd, 5, 5);
            const auto now = ConnectionStream::Clock::now();
            stream.beginRequest(now, now + std::chrono::seconds(10));
            bool closed = false;
            server.processRequest(stream, "127.0.0.1", 0, "127.0.0.1", 0, true, closed);
            stream.endRequest();
            ::shutdown(fd, SHUT_RDWR);
            ::close(fd);
        });
    };
    const int port = server.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port, 0);
    std::thread listener([&server] { server.listen_after_bind(); });
    const std::thread::id listenerId = listener.get_id();

    const std::string answer =
        exchange(port, "GET http://example.test/ping HTTP/1.1\r\nHost: elsewhere\r\nConnection: close\r\n\r\n");
    server.stop();
    listener.join();
    const std::lock_guard<std::mutex> lock(mutex);
    if (connection.joinable()) connection.join();

    EXPECT_EQ(accepted, 1) << "httplib no longer hands its accepted sockets to process_and_close_socket";
    EXPECT_EQ(acceptedOn, listenerId) << "the task queue no longer runs the hook on the accepting thread";
    EXPECT_EQ(answer.rfind("HTTP/1.1 200", 0), 0u) << answer;
    // The absolute-form target's authority replaced Host (ServerCore::originForm).
    EXPECT_NE(answer.find("\r\n\r\nhost=example.test"), std::string::npos) << answer;
}

// A body's declared length is room in req.body before httplib appends to it,
// a multipart one's too (received as bytes, its type put aside: MultipartBody.h);
// one over the limit (refused unread) and a chunked one (no length) get none.
TEST(ServerCoreTest, ABodysDeclaredLengthIsReservedBeforeItIsRead) {
    const std::size_t limit = std::size_t(1) << 20;
    httplib::Request plain;
    plain.headers.emplace("Content-Length", "100000");
    ServerCore::reserveDeclaredBody(plain, limit);
    EXPECT_GE(plain.body.capacity(), 100000u);

    httplib::Request over;
    over.headers.emplace("Content-Length", std::to_string(limit + 1));
    ServerCore::reserveDeclaredBody(over, limit);
    EXPECT_LT(over.body.capacity(), 100000u);

    httplib::Request form;
    form.headers.emplace("Content-Length", "100000");
    form.headers.emplace("Content-Type", "multipart/form-data; boundary=x");
    holdMultipartType(form);
    EXPECT_FALSE(form.is_multipart_form_data()) << "httplib must receive it as bytes";
    ServerCore::reserveDeclaredBody(form, limit);
    EXPECT_GE(form.body.capacity(), 100000u);
    form.body = "--x\r\nContent-Disposition: form-data; name=\"scene\"\r\n\r\n{}\r\n--x--";
    EXPECT_FALSE(readHeldMultipart(form));
    EXPECT_TRUE(form.is_multipart_form_data());
    EXPECT_EQ(form.form.get_field("scene"), "{}");
    EXPECT_TRUE(form.body.empty()) << "the part holds its bytes";

    // A client's own header of the name the type is put aside under is dropped, not read.
    httplib::Request forged;
    forged.headers.emplace("Content-Type", "application/json");
    forged.headers.emplace("Phongd-Held-Content-Type", "multipart/form-data; boundary=x");
    holdMultipartType(forged);
    EXPECT_FALSE(readHeldMultipart(forged));
    EXPECT_FALSE(forged.is_multipart_form_data());

    httplib::Request chunked;
    chunked.headers.emplace("Transfer-Encoding", "chunked");
    ServerCore::reserveDeclaredBody(chunked, limit);
    EXPECT_LT(chunked.body.capacity(), 100000u);
}

}  // namespace
}  // namespace phongd
