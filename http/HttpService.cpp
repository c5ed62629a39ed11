#include "HttpService.h"

#include "HttpProblem.h"
#include "HttpServiceImpl.h"
#include "Log.h"
#include "MultipartBody.h"
#include "RequestChecks.h"

#include <sys/socket.h>

namespace phongd {

HttpService::HttpService(const ServiceConfig& config, RenderQueue& queue)
    : m_impl(std::make_unique<Impl>(config, queue)) {
    m_impl->install();
}

HttpService::~HttpService() = default;

int HttpService::bind() {
    if (m_impl->config.port == 0) return m_impl->server.bind_to_any_port(m_impl->config.host);
    return m_impl->server.bind_to_port(m_impl->config.host, m_impl->config.port) ? m_impl->config.port : -1;
}

bool HttpService::run() { return m_impl->server.listen_after_bind(); }

void HttpService::markStopping() { m_impl->stopping = true; }

void HttpService::stop() {
    // On connections already open, /v1/ready says 503 before the drain begins.
    markStopping();
    m_impl->server.stop();
}

bool HttpService::drain(std::chrono::milliseconds drainTime) {
    Impl& impl = *m_impl;
    impl.connections.beginDrain();
    const auto until = SteadyClock::now() + drainTime;
    const int open = impl.connections.open();
    const bool drained = impl.connections.waitUntilNone(until);
    if (!drained) {
        // What is left is cancelled, and its clients are given a moment to be
        // answered 503 (a renderer stops at its next check) before every
        // connection still open is closed.
        constexpr auto kAnswerCancelled = std::chrono::seconds(1);
        impl.queue.cancelAll();
        impl.connections.waitUntilNone(SteadyClock::now() + kAnswerCancelled);
        impl.connections.closeAll();
        impl.connections.waitUntilNone();
    }
    logEvent(drained ? LogLevel::Info : LogLevel::Warning,
             {{"msg", "drained"}, {"connections_open_at_start", open}, {"in_time", drained}});
    return drained;
}

void HttpService::Impl::install() {
    // httplib's default also sets SO_REUSEPORT, with which a second phongd on
    // a busy port binds it too and the kernel splits the connections between
    // them. SO_REUSEADDR alone restarts over old connections in TIME_WAIT, and
    // a second listener fails to bind (serve's exit 69).
    server.set_socket_options([](socket_t sock) {
        const int yes = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    server.new_task_queue = [] { return new AcceptingThreadQueue(); };
    server.onAccepted = [this](int fd) { accepted(fd); };
    server.set_payload_max_length(config.maxBodyBytes);
    server.set_read_timeout(config.readTimeoutSeconds, 0);
    server.set_write_timeout(config.writeTimeoutSeconds, 0);
    server.set_keep_alive_timeout(config.keepAliveTimeoutSeconds);
    server.set_keep_alive_max_count(static_cast<std::size_t>(config.keepAliveMaxRequests));

    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
        return checkRequest(req, res);
    });
    // A multipart body, received as bytes (ServerCore), read into req.form
    // before its handler sees it (MultipartBody.h); httplib said 400 to a
    // body that is not valid, and so does this, with why.
    server.set_pre_request_handler([this](const httplib::Request& req, httplib::Response& res) {
        if (auto fault = readHeldMultipart(const_cast<httplib::Request&>(req))) {
            answer(res, problem(400, "the multipart/form-data body is not valid: " + *fault));
            return httplib::Server::HandlerResponse::Handled;
        }
        return httplib::Server::HandlerResponse::Unhandled;
    });
    // httplib answers "Expect: 100-continue" before routing: refuse there a body
    // that checkRequest would refuse, instead of inviting it.
    server.set_expect_100_continue_handler([this](const httplib::Request& req, httplib::Response& res) {
        if (declaresBodyOver(req, config.maxBodyBytes)) {
            res.set_header("X-Request-Id", requestIdFor(req));
            answerBodyOverLimit(res, config.maxBodyBytes);
            return 413;
        }
        if (!reserveBody(req)) {  // invite no body past the budget either
            res.set_header("X-Request-Id", requestIdFor(req));
            answerBodyBudget(res);
            return 503;
        }
        return 100;
    });
    // Any error answer without a body of ours (httplib's own 400, 404, 413, 431 …)
    // becomes a problem document too.
    server.set_error_handler([this](const httplib::Request&, httplib::Response& res) {
        if (t_request && t_request->stream->limitPassed()) {
            // httplib's 400 for a body still coming at the render deadline.
            answer(res, problem(504, "the scene was not read within the deadline of " +
                                         std::to_string(config.renderDeadlineMs) + " ms: its body was still arriving",
                                "urn:phongd:problem:deadline"));
            return httplib::Server::HandlerResponse::Handled;
        }
        if (t_request && t_request->stream->deadlinePassed()) {
            // httplib's 400 for a body cut short by the request's deadline.
            answer(res, problem(408, "the request was not received within " + std::to_string(config.requestTimeoutMs) +
                                         " ms"));
            return httplib::Server::HandlerResponse::Handled;
        }
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        answer(res, problem(res.status, ""));
        return httplib::Server::HandlerResponse::Handled;
    });
    // Handlers are written not to throw; should one, the client learns nothing of why.
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
        std::string what = "unknown";
        try {
            if (error) std::rethrow_exception(error);
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
        logEvent(LogLevel::Error, {{"msg", "handler threw"}, {"detail", what}});
        answer(res, problem(500, "internal error"));
    });
    // Draining: an answer begun before the drain still closes its connection.
    server.set_post_routing_handler([this](const httplib::Request&, httplib::Response& res) {
        if (!connections.draining()) return;
        res.headers.erase("Keep-Alive");
        res.set_header("Connection", "close");
    });
    server.set_logger([this](const httplib::Request& req, const httplib::Response& res) { logRequest(req, res); });

    installRoutes(server, *this);
}

}  // namespace phongd
