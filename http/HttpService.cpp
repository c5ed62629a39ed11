#include "HttpService.h"

#include "ApiDocuments.h"
#include "Base64.h"
#include "BuildInfo.h"
#include "ComparisonJson.h"
#include "ConnectionGuard.h"
#include "ConnectionStream.h"
#include "Cors.h"
#include "ImageCache.h"
#include "ImageEncoder.h"
#include "LimitTable.h"
#include "Log.h"
#include "MeshUpload.h"
#include "Metrics.h"
#include "MultipartScene.h"
#include "Milliseconds.h"
#include "OpenImageIOPlugin.h"
#include "PlanJson.h"
#include "Playground.h"
#include "Problem.h"
#include "Routes.h"
#include "SceneParser.h"
#include "TraceContext.h"
#include "WorkBudget.h"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <optional>
#include <system_error>
#include <thread>

#ifndef PHONGD_VERSION
#define PHONGD_VERSION "unknown"
#endif

namespace phongd {

namespace {

using nlohmann::json;

void answer(httplib::Response& res, const Problem& problem) {
    res.status = problem.status;
    res.set_content(problem.toJson(), kProblemContentType);
}

Problem problem(int status, std::string detail, std::string type = "about:blank") {
    Problem p;
    p.status = status;
    p.type = std::move(type);
    p.detail = std::move(detail);
    return p;
}

// A request id the client may choose (for tracing across services) when it is
// short and plain; otherwise phongd makes one.
std::string requestIdFor(const httplib::Request& req) {
    const std::string given = req.get_header_value("X-Request-Id");
    bool plain = !given.empty() && given.size() <= 64;
    for (char c : given) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.');
    if (plain) return given;
    static std::atomic<unsigned long long> counter{0};
    static const unsigned long long epoch =
        static_cast<unsigned long long>(std::chrono::system_clock::now().time_since_epoch().count());
    char id[40];
    std::snprintf(id, sizeof id, "%08llx-%06llx", epoch & 0xffffffffULL, ++counter);
    return id;
}

// One request on its connection's thread, from its first byte to the end of
// its answer's last write. The connection's thread reads the request, runs its
// handler and writes its answer, so the record can travel in a thread-local.
// httplib calls its logger before it writes the answer: the logger only keeps
// the line here, and the connection's loop writes it once the answer is sent,
// with the whole time and whether the answer reached the socket.
struct RequestRecord {
    SteadyClock::time_point start;  // the first byte (a new connection: its accept)
    ConnectionStream* stream = nullptr;
    std::optional<json> line;  // the log line, kept by the logger
    bool closes = false;       // the answer says Connection: close
    bool clientGone = false;   // the client went away before its answer
    std::size_t bodyBytes = 0;  // reserved from the bodies' budget until the request ends
    const char* rejection = RejectReason::kOther;  // why, where the answer is a 503
    bool cacheHit = false;                         // answered from the image cache
};
thread_local RequestRecord* t_request = nullptr;

SteadyClock::time_point requestStart() { return t_request ? t_request->start : SteadyClock::now(); }

// How long a connection closed with its client still sending reads on before
// it closes (ConnectionStream::discardUntilClosed): long enough for a body on
// loopback or a fast network to end, short enough not to hold the slot.
constexpr std::chrono::milliseconds kDiscardBeforeClose{2000};

// Time kept back from a render's deadline for encoding its image: the encoders
// run at a few ns a pixel (docs/speed.md); 20 ns a pixel leaves room for EXR
// and a busy machine, and never more than a quarter of the deadline.
std::chrono::milliseconds encodeReserve(const ImageOptions& image, int deadlineMs) {
    const double pixels = double(image.width) * double(image.height);
    const auto reserve = static_cast<long long>(pixels * 20e-6);
    return std::chrono::milliseconds(std::min<long long>(reserve, deadlineMs / 4));
}

// A media type's type and subtype are case-insensitive (RFC 9110 §8.3.1), and
// optional white space may stand around the parameters' ';'.
bool isJsonContentType(const std::string& value) {
    std::string type = value.substr(0, value.find(';'));
    type.erase(0, type.find_first_not_of(" \t"));
    type.erase(type.find_last_not_of(" \t") + 1);
    std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return type == "application/json";
}

// Whether the request declares a body over the limit. Decided from
// Content-Length alone, so a client that declares 100 MB and sends 1 byte is
// answered at once instead of after the read timeout, and no 100 Continue
// invites a body that would be refused.
bool declaresBodyOver(const httplib::Request& req, std::size_t limit) {
    const std::string length = req.get_header_value("Content-Length");
    if (length.empty() || length.find_first_not_of("0123456789") != std::string::npos) return false;  // httplib's 400
    if (length.size() > 19) return true;  // past any 64-bit count
    return std::stoull(length) > limit;
}

// The body's declared length, once it is known to be within the limit.
std::size_t declaredLength(const httplib::Request& req) {
    const std::string length = req.get_header_value("Content-Length");
    if (length.empty() || length.size() > 19 || length.find_first_not_of("0123456789") != std::string::npos) return 0;
    return static_cast<std::size_t>(std::stoull(length));
}

// Whether If-None-Match names the ETag (RFC 9110 §13.1.2: weak comparison,
// so a W/ prefix is ignored; "*" matches any current representation).
bool ifNoneMatchMatches(const httplib::Request& req, const std::string& etag) {
    if (!req.has_header("If-None-Match")) return false;
    const std::string value = req.get_header_value("If-None-Match");
    for (std::size_t at = 0; at < value.size();) {
        std::size_t end = value.find(',', at);
        if (end == std::string::npos) end = value.size();
        std::string tag = value.substr(at, end - at);
        tag.erase(0, tag.find_first_not_of(" \t"));
        tag.erase(tag.find_last_not_of(" \t") + 1);
        if (tag.rfind("W/", 0) == 0) tag.erase(0, 2);
        if (tag == "*" || tag == etag) return true;
        at = end + 1;
    }
    return false;
}

// Expect's one defined value, which is case-insensitive (RFC 9110 §10.1.1).
bool isContinueExpectation(std::string value) {
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    std::transform(value.begin(), value.end(), value.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return value == "100-continue";
}

// If-None-Match: * alone, which asks whether any image is held at all.
bool isAnyEtag(const httplib::Request& req) {
    std::string value = req.get_header_value("If-None-Match");
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    return req.has_header("If-None-Match") && value == "*";
}

// The answer to a body declared over the limit, before it is read or invited.
void answerBodyOverLimit(httplib::Response& res, std::size_t limit) {
    answer(res, problem(413, "the body is over the limit of " + std::to_string(limit) + " bytes"));
}

// glMaxSamples: the driver's GL_MAX_SAMPLES where a worker has reported it:
// the limit in force is the smaller of it and the configured one.
json limitsJson(const ServiceConfig& config, std::optional<int> glMaxSamples) {
    json limits = {{"max_body_bytes", config.maxBodyBytes},
                   {"max_body_bytes_in_flight", std::max(config.maxBodyBytesInFlight, config.maxBodyBytes)}};
    for (const LimitDescriptor& limit : limitTable()) {
        if (limit.inInfo) limits[limit.name] = limitValue(config.limits, limit);
    }
    if (glMaxSamples) limits["max_samples"] = std::min(config.limits.maxSamples, *glMaxSamples);
    limits.update({{"render_deadline_ms", config.renderDeadlineMs}, {"queue_capacity", config.queueCapacity},
                   {"read_timeout_s", config.readTimeoutSeconds}, {"write_timeout_s", config.writeTimeoutSeconds},
                   {"keep_alive_timeout_s", config.keepAliveTimeoutSeconds},
                   {"keep_alive_max_requests", config.keepAliveMaxRequests},
                   {"max_connections", config.maxConnections},
                   {"max_connections_per_client", config.maxConnectionsPerClient},
                   {"request_timeout_ms", config.requestTimeoutMs},
                   {"drain_ms", config.drainMs}});
    return limits;
}

}  // namespace

// httplib's server with the connections handed to phongd: httplib accepts,
// parses, routes and writes; ConnectionGuard and each connection's own thread
// decide how long a connection and a request may take (docs/operations.md).
class ServerCore final : public httplib::Server {
public:
    std::function<void(int)> onAccepted;  // on the accepting thread

    bool processRequest(httplib::Stream& stream, const std::string& remoteAddr, int remotePort,
                        const std::string& localAddr, int localPort, bool closeConnection, bool& connectionClosed) {
        return process_request(stream, remoteAddr, remotePort, localAddr, localPort, closeConnection,
                               connectionClosed, originForm);
    }

    // An absolute-form target ("GET http://host/v1/health", as a client sends
    // to a proxy) names the same resource as its path: RFC 9112 §3.2.2 says a
    // server must accept it, and that its authority replaces Host.
    static void originForm(httplib::Request& req) {
        const std::size_t scheme = req.target.find("://");
        if (scheme == std::string::npos || req.target.find('/') < scheme) return;
        std::string lowered = req.target.substr(0, scheme);
        std::transform(lowered.begin(), lowered.end(), lowered.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (lowered != "http" && lowered != "https") return;
        const std::size_t authority = scheme + 3;
        const std::size_t pathStart = std::min(req.target.find_first_of("/?", authority), req.target.size());
        const std::string host = req.target.substr(authority, pathStart - authority);
        std::string origin = req.target.substr(pathStart);
        if (origin.empty() || origin.front() != '/') origin.insert(0, "/");
        req.target = origin;
        req.path = httplib::decode_path_component(origin.substr(0, origin.find('?')));
        req.headers.erase("Host");
        req.headers.emplace("Host", host);
    }

private:
    // httplib's accept loop hands each accepted socket here (through the task
    // queue below, on the accepting thread itself).
    bool process_and_close_socket(socket_t sock) override {
        onAccepted(sock);
        return true;
    }
};

// Runs httplib's per-connection task at once, on the accepting thread: it only
// admits the socket and starts the connection's own thread.
class AcceptingThreadQueue final : public httplib::TaskQueue {
public:
    bool enqueue(std::function<void()> fn) override {
        fn();
        return true;
    }
    void shutdown() override {}
};

struct HttpService::Impl final : RouteHandlers {
    Impl(const ServiceConfig& c, RenderQueue& q)
        : config(c), queue(q), connections(c.maxConnections, c.maxConnectionsPerClient), cache(c.cacheBytes),
          meshes(c.meshStoreBytes), cors(c.corsOrigins) {}
    ~Impl() {
        // No connection thread may outlive the server it calls.
        connections.closeAll();
        queue.cancelAll();
        connections.waitUntilNone();
    }

    // What a job's request leaves for its answer.
    struct JobContext {
        double parseMs = 0.0;
        ImageOptions image;
        SteadyClock::time_point deadline;  // of the whole answer, encoding included
        std::string digest;                // a render's scene digest; empty: not cached
    };

    void install();
    void accepted(int fd);
    void refuse(int fd, const Problem& problem, const char* reason);
    void serveConnection(int fd, ConnectionGuard::Id id, SteadyClock::time_point acceptedAt);
    void finishRequest(RequestRecord& record, ConnectionStream& stream, bool sent, const std::string& peer);
    // Waits for a job's outcome; answers itself (and returns nullopt) when
    // the deadline passes or the client goes away, cancelling the job.
    std::optional<RenderOutcome> await(const httplib::Request& req, httplib::Response& res, RenderTicket& ticket,
                                       SteadyClock::time_point deadline);
    // Parses, checks, queues and waits; answers every failure itself (and
    // returns nullopt), so the callers only write a success.
    std::optional<RenderOutcome> execute(const httplib::Request& req, httplib::Response& res, JobKind kind,
                                         JobContext& context);
    bool pastDeadline(httplib::Response& res, const JobContext& context);
    // What beside the scene decides a render's bytes; empty while no worker
    // has said which GL renderer it has.
    std::string digestContext() const;
    // A render answered without rendering: 304 where the client holds the
    // image, or the cached image. False: render it.
    bool answerFromCache(const httplib::Request& req, httplib::Response& res, const JobContext& context);
    static std::string etagOf(const JobContext& context) { return "\"" + context.digest.substr(0, 32) + "\""; }
    static void setValidators(httplib::Response& res, const JobContext& context);
    // The routes' handlers (Routes.h).
    void render(const httplib::Request& req, httplib::Response& res) override;
    void compare(const httplib::Request& req, httplib::Response& res) override;
    void uploadMesh(const httplib::Request& req, httplib::Response& res) override;
    void health(const httplib::Request& req, httplib::Response& res) override;
    void ready(const httplib::Request& req, httplib::Response& res) override;
    void info(const httplib::Request& req, httplib::Response& res) override;
    void openApi(const httplib::Request& req, httplib::Response& res) override;
    void sceneSchema(const httplib::Request& req, httplib::Response& res) override;
    void scrapeMetrics(const httplib::Request& req, httplib::Response& res) override;
    void playground(const httplib::Request& req, httplib::Response& res) override;
    httplib::Server::HandlerResponse checkRequest(const httplib::Request& req, httplib::Response& res);
    // Reserves the request's declared body from the budget of bodies being
    // read or held at once; false (the caller answers 503) when it would pass it.
    bool reserveBody(const httplib::Request& req);
    void answerBodyBudget(httplib::Response& res);
    void logRequest(const httplib::Request& req, const httplib::Response& res);

    ServiceConfig config;
    const ServedApiDocuments documents = servedApiDocuments(config.limits);  // the schema with the limits in force
    RenderQueue& queue;
    ConnectionGuard connections;
    std::atomic<std::size_t> bodyBytesInFlight{0};
    std::atomic<bool> stopping{false};  // markStopping() or stop() was called
    ImageCache cache;
    MeshStore meshes;  // PUT /v1/meshes (MeshUpload.h)
    CorsPolicy cors;
    ServiceMetrics metrics;
    ServerCore server;
};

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

// Checks made on the headers alone, before any body is read or any route runs.
httplib::Server::HandlerResponse HttpService::Impl::checkRequest(const httplib::Request& req,
                                                                 httplib::Response& res) {
    res.set_header("X-Request-Id", requestIdFor(req));
    // Every answer is what its Content-Type says: no browser may sniff a
    // problem document or an image into a script.
    res.set_header("X-Content-Type-Options", "nosniff");
    // A caller's trace goes on through this request, as a span of phongd's own.
    if (const auto caller = parseTraceParent(req.get_header_value("traceparent"))) {
        res.set_header("traceparent", traceParentHeader(*caller, newSpanId()));
    }
    cors.decorate(req, res);
    if (const Route* route = routeFor(req.path)) {
        if (req.method == "OPTIONS") {
            res.status = 204;
            res.set_header("Allow", route->allow);
            cors.preflight(req, res, route->allow);
            return httplib::Server::HandlerResponse::Handled;
        }
        if (!route->allows(req.method)) {
            res.set_header("Allow", route->allow);
            answer(res, problem(405, req.method + " is not allowed on " + req.path + ": it answers " + route->allow));
            // A body sent with it is not read: the connection can't carry another request.
            if (req.has_header("Content-Length") || req.has_header("Transfer-Encoding")) {
                res.set_header("Connection", "close");
            }
            return httplib::Server::HandlerResponse::Handled;
        }
    }
    const bool chunked = req.has_header("Transfer-Encoding");
    const std::size_t lengths = req.get_header_value_count("Content-Length");
    if (req.has_header("Expect") && !isContinueExpectation(req.get_header_value("Expect"))) {
        // RFC 9110 §10.1.1: an expectation the server cannot meet is a 417.
        answer(res, problem(417, "the only expectation phongd meets is \"100-continue\""));
        if (lengths > 0 || chunked) res.set_header("Connection", "close");  // its body is not read
        return httplib::Server::HandlerResponse::Handled;
    }
    if (chunked && lengths > 0) {
        // Two framings for one body is how requests are smuggled past proxies.
        answer(res, problem(400, "a request may not carry both Transfer-Encoding and Content-Length"));
        return httplib::Server::HandlerResponse::Handled;
    }
    if (chunked) {
        answer(res, problem(411, "chunked request bodies are not accepted: send Content-Length"));
        return httplib::Server::HandlerResponse::Handled;
    }
    if (lengths > 1) {
        answer(res, problem(400, "a request may carry one Content-Length only"));
        return httplib::Server::HandlerResponse::Handled;
    }
    if (req.has_header("Content-Encoding")) {
        answer(res, problem(415, "compressed request bodies are not accepted"));
        return httplib::Server::HandlerResponse::Handled;
    }
    if ((req.method == "POST" || req.method == "PUT") && lengths == 0) {
        answer(res, problem(411, "a " + req.method + " must carry Content-Length"));
        return httplib::Server::HandlerResponse::Handled;
    }
    if (declaresBodyOver(req, config.maxBodyBytes)) {
        answerBodyOverLimit(res, config.maxBodyBytes);
        return httplib::Server::HandlerResponse::Handled;
    }
    if (!reserveBody(req)) {
        answerBodyBudget(res);
        return httplib::Server::HandlerResponse::Handled;
    }
    if (t_request && (req.method == "POST" || req.method == "PUT")) {
        // Every route with a body answers within the render deadline, which
        // runs from the request's first byte: a body still coming then is
        // not read on (the error handler's 504).
        t_request->stream->limitReadsTo(requestStart() + std::chrono::milliseconds(config.renderDeadlineMs));
        // Room for the whole body at once (its length is within the limit and
        // the budget): appended in 16 KiB reads, it was copied again each
        // time the string grew, a second for the largest on a busy machine.
        const_cast<httplib::Request&>(req).body.reserve(declaredLength(req));
    }
    return httplib::Server::HandlerResponse::Unhandled;
}

bool HttpService::Impl::reserveBody(const httplib::Request& req) {
    if (!t_request || t_request->bodyBytes > 0) return true;
    const std::size_t length = declaredLength(req);
    if (length == 0) return true;
    const std::size_t budget = std::max(config.maxBodyBytesInFlight, config.maxBodyBytes);
    std::size_t current = bodyBytesInFlight.load();
    do {
        if (current + length > budget) return false;
    } while (!bodyBytesInFlight.compare_exchange_weak(current, current + length));
    t_request->bodyBytes = length;
    return true;
}

void HttpService::Impl::answerBodyBudget(httplib::Response& res) {
    if (t_request) t_request->rejection = RejectReason::kBodyBudget;
    res.set_header("Retry-After", "1");
    answer(res, problem(503, "the service is reading as many request bodies as it may hold; retry",
                        "urn:phongd:problem:busy"));
}

// httplib's logger, called just before the answer is written: the line is
// kept, and written by finishRequest once the answer has been sent.
void HttpService::Impl::logRequest(const httplib::Request& req, const httplib::Response& res) {
    const Route* route = routeFor(req.path);
    const std::string routeLabel = route ? route->match : "other";
    metrics.countAnswer(routeLabel, req.method, res.status);
    if (res.status == 503) metrics.countRejection(routeLabel, t_request ? t_request->rejection : RejectReason::kOther);
    if (t_request) {
        const char* result = res.status == 304   ? RequestResult::kNotModified
                             : res.status >= 500 ? RequestResult::kServerError
                             : res.status >= 400 ? RequestResult::kClientError
                             : t_request->cacheHit ? RequestResult::kCacheHit
                                                   : RequestResult::kOk;
        metrics.observeRequest(routeLabel, result, millisecondsBetween(t_request->start, SteadyClock::now()) / 1000.0);
    }
    json fields = {{"msg", "request"},
                   {"id", res.get_header_value("X-Request-Id")},
                   {"method", req.method},
                   {"path", req.path},
                   {"status", res.status},
                   {"bytes", res.body.size()},
                   {"peer", req.remote_addr}};
    if (res.has_header("Server-Timing")) fields["timing"] = res.get_header_value("Server-Timing");
    // The caller's trace and span, and ours (checkRequest answered with it).
    if (const auto caller = parseTraceParent(req.get_header_value("traceparent"))) {
        fields["trace_id"] = caller->traceId;
        fields["parent_id"] = caller->parentId;
        const std::string ours = res.get_header_value("traceparent");
        if (ours.size() >= 52) fields["span_id"] = ours.substr(36, 16);
    }
    if (!t_request) {
        logEvent(res.status >= 500 ? LogLevel::Warning : LogLevel::Info, std::move(fields));
        return;
    }
    if (t_request->clientGone) fields["status"] = 499;  // nginx's word for it: nobody is there to read it
    t_request->closes = res.get_header_value("Connection") == "close";
    t_request->line = std::move(fields);
}

void HttpService::Impl::finishRequest(RequestRecord& record, ConnectionStream& stream, bool sent,
                                      const std::string& peer) {
    json line;
    if (record.line) {
        line = std::move(*record.line);
    } else {
        if (stream.bytesOfRequest() == 0) return;  // the connection closed between requests
        // The request began and httplib wrote no answer: its deadline passed
        // while its head was read, or its first line was too long to parse.
        const bool bareLineFeed = stream.bareLineFeed();
        const bool tooLong = !bareLineFeed && !stream.requestLineEnded() && !stream.deadlinePassed();
        const Problem p = bareLineFeed ? problem(400, "the request's head must end its lines with CR LF, not LF alone")
                          : tooLong    ? problem(414, "the request line is too long")
                                       : problem(408, "the request was not received within " +
                                                          std::to_string(config.requestTimeoutMs) + " ms");
        if (stream.deadlinePassed() || tooLong || bareLineFeed) {
            const char* reason = bareLineFeed ? " Bad Request" : tooLong ? " URI Too Long" : " Request Timeout";
            std::string body = p.toJson();
            std::string text = "HTTP/1.1 " + std::to_string(p.status) + reason +
                               "\r\nContent-Type: " + kProblemContentType + "\r\nContent-Length: " +
                               std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
            sent = httplib::detail::write_data(stream, text.data(), text.size());
            line = {{"msg", "request"}, {"method", nullptr}, {"path", nullptr}, {"status", p.status},
                    {"bytes", body.size()}, {"peer", peer}};
        } else {
            return;  // the client closed the connection mid-request: nothing to answer
        }
    }
    // A client known to have left got nothing, whatever the socket took.
    const bool delivered = sent && !stream.writeFailed() && !record.clientGone;
    line["ms"] = millisecondsBetween(record.start, SteadyClock::now());
    line["sent"] = delivered;
    const LogLevel level = line.value("status", 0) >= 500 || !delivered ? LogLevel::Warning : LogLevel::Info;
    logEvent(level, std::move(line));
}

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
    httplib::detail::get_remote_ip_and_port(fd, peer, peerPort);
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

std::optional<RenderOutcome> HttpService::Impl::await(const httplib::Request& req, httplib::Response& res,
                                                     RenderTicket& ticket, SteadyClock::time_point deadline) {
    // A client that goes away is noticed within this, and its job cancelled.
    constexpr auto kClientCheck = std::chrono::milliseconds(50);
    for (;;) {
        const auto next = std::min(SteadyClock::now() + kClientCheck, deadline);
        if (ticket.outcome.wait_until(next) == std::future_status::ready) break;
        if (SteadyClock::now() >= deadline) {
            queue.cancel(ticket, true);
            answer(res, problem(504, "the render did not finish within " + std::to_string(config.renderDeadlineMs) +
                                         " ms", "urn:phongd:problem:deadline"));
            return std::nullopt;
        }
        if (req.is_connection_closed()) {
            queue.cancel(ticket, false);
            if (t_request) t_request->clientGone = true;
            if (t_request) t_request->rejection = RejectReason::kClientGone;
            answer(res, problem(503, "the client closed the connection; its render was cancelled"));
            return std::nullopt;
        }
    }
    try {
        return ticket.outcome.get();
    } catch (const std::future_error&) {
        // Cancelled unstarted at the end of a shutdown's drain.
        if (t_request) t_request->rejection = RejectReason::kStopping;
        res.set_header("Retry-After", "1");
        answer(res, problem(503, "the service is stopping"));
        return std::nullopt;
    }
}

std::optional<RenderOutcome> HttpService::Impl::execute(const httplib::Request& req, httplib::Response& res,
                                                       JobKind kind, JobContext& context) {
    const SteadyClock::time_point arrival = SteadyClock::now();
    const SteadyClock::time_point deadline = requestStart() + std::chrono::milliseconds(config.renderDeadlineMs);
    context.deadline = deadline;
    // The files of one request are bounded by its body, whatever the set's default.
    Limits fileLimits = config.limits;
    fileLimits.maxFileSetBytes = config.maxBodyBytes;
    MemoryFileSet files(fileLimits);
    // The scene alone (application/json), or with its files (multipart/form-data, MultipartScene.h).
    const std::string* sceneText = &req.body;
    if (req.is_multipart_form_data()) {
        if (auto refused = readMultipartScene(req.form, files, sceneText)) {
            answer(res, *refused);
            return std::nullopt;
        }
    } else if (!isJsonContentType(req.get_header_value("Content-Type"))) {
        answer(res, problem(415, "the body must be a scene as application/json, or multipart/form-data with "
                                 "the scene in a part named \"scene\" and its files in parts named by their names"));
        return std::nullopt;
    }

    const std::string digestFor = kind == JobKind::Render ? digestContext() : std::string();
    // The parse runs under the request's deadline too, and stops when its client leaves.
    WorkBudget budget(deadline, [&req] { return req.is_connection_closed(); });
    ParseResult parsed;
    try {
        WorkBudget::Scope scope(budget);
        MeshStore::Use uploaded(meshes);  // "mesh": "sha256:…" names one of these
        parsed = parseScene(*sceneText, config.limits, digestFor, files);
    } catch (const WorkBudgetSpent& spent) {
        context.parseMs = millisecondsBetween(arrival, SteadyClock::now());
        if (spent.reason == WorkBudgetSpent::Reason::ClientGone) {
            if (t_request) t_request->clientGone = true;
            answer(res, problem(503, "the client closed the connection; reading its scene was stopped"));
        } else {
            answer(res, problem(504, "the scene was not read within the deadline of " +
                                         std::to_string(config.renderDeadlineMs) + " ms",
                                "urn:phongd:problem:deadline"));
        }
        return std::nullopt;
    }
    context.parseMs = millisecondsBetween(arrival, SteadyClock::now());
    if (parsed.syntax) {
        Problem p = problem(400, "malformed JSON: " + parsed.syntax->message, "urn:phongd:problem:malformed-json");
        p.hasPosition = true;
        p.byte = parsed.syntax->byte;
        p.line = parsed.syntax->line;
        p.column = parsed.syntax->column;
        answer(res, p);
        return std::nullopt;
    }
    if (!parsed.ok()) {
        Problem p = problem(422, parsed.problemsTruncated ? "the scene is not valid (more problems not shown)"
                                                          : "the scene is not valid",
                            "urn:phongd:problem:invalid-scene");
        p.errors = std::move(parsed.problems);
        answer(res, p);
        return std::nullopt;
    }
    if (kind == JobKind::Compare && parsed.scene->render.shading == ShadingMethod::Reference) {
        Problem p = problem(422, "compare measures a GL method against the reference", "urn:phongd:problem:invalid-scene");
        p.errors.push_back({"/render/shading", "must be \"auto\", \"flat\", \"gouraud\" or \"phong\" to compare"});
        answer(res, p);
        return std::nullopt;
    }

    context.image = parsed.scene->image;
    context.digest = std::move(parsed.digest);
    if (!context.digest.empty() && answerFromCache(req, res, context)) return std::nullopt;
    // The renderer stops early enough to leave the encoding its time.
    const SteadyClock::time_point renderDeadline = deadline - encodeReserve(context.image, config.renderDeadlineMs);
    auto submitted = queue.submit(std::move(*parsed.scene), renderDeadline, kind);
    if (!submitted) {
        if (t_request) t_request->rejection = RejectReason::kQueueFull;
        res.set_header("Retry-After", "1");
        answer(res, problem(503, "every render worker is busy and the queue is full", "urn:phongd:problem:busy"));
        return std::nullopt;
    }
    std::optional<RenderOutcome> awaited = await(req, res, *submitted, renderDeadline);
    if (!awaited) return std::nullopt;
    RenderOutcome outcome = std::move(*awaited);
    switch (outcome.status) {
    case RenderOutcome::Status::Rendered: return outcome;
    case RenderOutcome::Status::SceneError: {
        Problem p = problem(422, "the scene is over a limit of this service", "urn:phongd:problem:invalid-scene");
        p.errors.push_back({outcome.pointer, outcome.detail});
        answer(res, p);
        return std::nullopt;
    }
    case RenderOutcome::Status::OutOfMemory:
        logEvent(LogLevel::Warning, {{"msg", "render out of memory"}, {"detail", outcome.detail}});
        if (t_request) t_request->rejection = RejectReason::kOutOfMemory;
        res.set_header("Retry-After", "5");
        answer(res, problem(503, "the renderer is out of memory; retry later or ask for a smaller image"));
        return std::nullopt;
    case RenderOutcome::Status::Expired:
        answer(res, problem(504, "the render passed its deadline of " + std::to_string(config.renderDeadlineMs) + " ms",
                            "urn:phongd:problem:deadline"));
        return std::nullopt;
    case RenderOutcome::Status::Cancelled:
        // Cancelled by a shutdown's drain (a client that left was answered above).
        if (t_request) t_request->rejection = RejectReason::kStopping;
        res.set_header("Retry-After", "1");
        answer(res, problem(503, "the service is stopping"));
        return std::nullopt;
    case RenderOutcome::Status::Failed:
        logEvent(LogLevel::Error, {{"msg", "render failed"}, {"detail", outcome.detail}});
        answer(res, problem(500, "the render failed"));
        return std::nullopt;
    }
    return std::nullopt;
}

// The deadline covers the whole answer: an image encoded too late is a 504, not a late 200.
bool HttpService::Impl::pastDeadline(httplib::Response& res, const JobContext& context) {
    if (SteadyClock::now() <= context.deadline) return false;
    res.headers.erase("Server-Timing");
    answer(res, problem(504, "the answer was not ready within " + std::to_string(config.renderDeadlineMs) + " ms",
                        "urn:phongd:problem:deadline"));
    return true;
}

void HttpService::Impl::render(const httplib::Request& req, httplib::Response& res) {
    JobContext context;
    std::optional<RenderOutcome> outcome = execute(req, res, JobKind::Render, context);
    if (!outcome) return;

    // Encoding runs here, on the HTTP thread, while the worker draws the next frame.
    const SteadyClock::time_point encodeStart = SteadyClock::now();
    EncodedImage encoded;
    try {
        encoded = encodeImage(outcome->image, context.image);
    } catch (const std::exception& error) {
        logEvent(LogLevel::Error, {{"msg", "encode failed"}, {"detail", error.what()}});
        answer(res, problem(500, "the image could not be encoded"));
        return;
    }
    const double encodeMs = millisecondsBetween(encodeStart, SteadyClock::now());
    char timing[240];
    // render includes plan: the planner runs at the start of the frame.
    std::snprintf(timing, sizeof timing,
                  "parse;dur=%.3f, %squeue;dur=%.3f, plan;dur=%.3f, render;dur=%.3f, encode;dur=%.3f", context.parseMs,
                  context.digest.empty() ? "" : "cache;desc=\"miss\", ", outcome->queuedMs,
                  outcome->plan ? outcome->plan->planningMs : 0.0, outcome->timings.drawMs + outcome->timings.readbackMs,
                  encodeMs);
    if (pastDeadline(res, context)) return;
    metrics.countRender(outcome->queuedMs, outcome->timings.drawMs + outcome->timings.readbackMs, encodeMs,
                        outcome->timings.triangles);
    res.set_header("Server-Timing", timing);
    CachedImage cached;
    if (outcome->plan) {
        cached.planHeader = outcome->plan->header();
        cached.planWarning = planWarning(*outcome->plan);
        res.set_header("Phongd-Plan", cached.planHeader);
        if (!cached.planWarning.empty()) res.set_header("Phongd-Warning", cached.planWarning);
    }
    cached.verifiedHeader = outcome->verifiedHeader;
    if (!cached.verifiedHeader.empty()) res.set_header("Phongd-Verified-Error", cached.verifiedHeader);
    res.status = 200;
    res.set_content(reinterpret_cast<const char*>(encoded.bytes.data()), encoded.bytes.size(), encoded.contentType);
    if (context.digest.empty()) {
        res.set_header("Cache-Control", "no-store");  // no digest, no ETag: nothing to revalidate with
        return;
    }
    setValidators(res, context);
    cached.bytes = std::move(encoded.bytes);
    cached.contentType = encoded.contentType;
    cache.insert(context.digest, std::move(cached));
}

void HttpService::Impl::setValidators(httplib::Response& res, const JobContext& context) {
    // A strong validator: the same digest is the same bytes. 128 of its bits
    // make the tag; the cache is keyed by all 256.
    res.set_header("ETag", etagOf(context));
    // The client may keep the image and must ask again before using it (a
    // 304 costs a parse): a new build or GL renderer changes the bytes.
    res.set_header("Cache-Control", "no-cache");
}

std::string HttpService::Impl::digestContext() const {
    const auto info = queue.info();
    if (!info) return {};
    // The limits the planner reads change the image of one scene (LimitTable.h).
    return std::string("phongd ") + PHONGD_VERSION + " " + buildCommit() + "\n" + info->backend + "\n" + info->vendor +
           "\n" + info->renderer + "\n" + info->version + "\n" + limitsDigestContext(config.limits);
}

bool HttpService::Impl::answerFromCache(const httplib::Request& req, httplib::Response& res,
                                        const JobContext& context) {
    char timing[160];
    if (isAnyEtag(req)) {
        // "*": true only when no image of the scene is held (RFC 9110
        // §13.1.2), and then rendered as usual; false on a POST is a 412.
        if (!cache.find(context.digest)) return false;
        answer(res, problem(412, "If-None-Match: * and the image of this scene is held: nothing was rendered"));
        return true;
    }
    if (ifNoneMatchMatches(req, etagOf(context))) {
        setValidators(res, context);
        std::snprintf(timing, sizeof timing, "parse;dur=%.3f, cache;desc=\"not-modified\"", context.parseMs);
        res.set_header("Server-Timing", timing);
        res.status = 304;
        return true;
    }
    const auto lookupStart = SteadyClock::now();
    const std::shared_ptr<const CachedImage> hit = cache.find(context.digest);
    if (!hit) return false;
    if (t_request) t_request->cacheHit = true;
    setValidators(res, context);
    std::snprintf(timing, sizeof timing, "parse;dur=%.3f, cache;desc=\"hit\";dur=%.3f", context.parseMs,
                  millisecondsSince(lookupStart));
    res.set_header("Server-Timing", timing);
    if (!hit->planHeader.empty()) res.set_header("Phongd-Plan", hit->planHeader);
    if (!hit->planWarning.empty()) res.set_header("Phongd-Warning", hit->planWarning);
    if (!hit->verifiedHeader.empty()) res.set_header("Phongd-Verified-Error", hit->verifiedHeader);
    res.status = 200;
    res.set_content(reinterpret_cast<const char*>(hit->bytes.data()), hit->bytes.size(), hit->contentType);
    return true;
}

void HttpService::Impl::compare(const httplib::Request& req, httplib::Response& res) {
    JobContext context;
    std::optional<RenderOutcome> outcome = execute(req, res, JobKind::Compare, context);
    if (!outcome) return;
    const Comparison& comparison = *outcome->comparison;
    json body = comparisonJson(comparison);
    const std::string heatmap = req.get_param_value("heatmap");
    if (heatmap == "1" || heatmap == "true") {
        const std::vector<std::uint8_t> png = heatmapPng(comparison);
        // api/Base64's encoder: the OpenImageIO plugin is not loaded for it.
        body["heatmap_png_base64"] =
            encodeBase64(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    }
    char timing[200];
    std::snprintf(timing, sizeof timing, "parse;dur=%.3f, queue;dur=%.3f, render;dur=%.3f, reference;dur=%.3f",
                  context.parseMs, outcome->queuedMs, comparison.methodMs, comparison.referenceMs);
    if (pastDeadline(res, context)) return;
    res.set_header("Server-Timing", timing);
    res.set_header("Cache-Control", "no-store");
    res.set_content(body.dump(), "application/json");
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

void HttpService::Impl::uploadMesh(const httplib::Request& req, httplib::Response& res) {
    const MeshUploadAnswer uploaded = phongd::uploadMesh(req, meshes, config.limits, config.maxBodyBytes,
                                                         requestStart() + std::chrono::milliseconds(config.renderDeadlineMs));
    if (uploaded.problem) {
        answer(res, *uploaded.problem);
        return;
    }
    res.status = uploaded.status;
    res.set_content(uploaded.body, "application/json");
}

// Alive unless a render is stuck far past its deadline: only a restart helps then.
void HttpService::Impl::health(const httplib::Request&, httplib::Response& res) {
    const QueueReadiness r = queue.readiness();
    if (r.wedged) {
        answer(res, problem(503, r.reason, "urn:phongd:problem:wedged"));
    } else {
        res.set_content(R"({"status":"ok"})", "application/json");
    }
}

// Whether to send this instance work now (docs/operations.md).
void HttpService::Impl::ready(const httplib::Request&, httplib::Response& res) {
    QueueReadiness r = queue.readiness();
    if (r.ready && (stopping || connections.draining())) r = {false, false, "the service is stopping"};
    if (r.ready && connections.open() * 10 >= connections.limit() * 9) {
        r = {false, false, "the connections are near their limit"};
    }
    if (r.ready) {
        res.set_content(R"({"status":"ready"})", "application/json");
    } else {
        res.set_header("Retry-After", "1");
        answer(res, problem(503, r.reason, "urn:phongd:problem:not-ready"));
    }
}

void HttpService::Impl::info(const httplib::Request&, httplib::Response& res) {
    const auto workerInfo = queue.info();
    json body = {{"name", "phongd"}, {"version", PHONGD_VERSION}, {"workers", queue.workerCount()},
                 {"reference_threads", queue.referenceThreadCount()}, {"connections", connections.open()},
                 {"limits", limitsJson(config, workerInfo ? std::optional<int>(workerInfo->maxSamples) : std::nullopt)}};
    const ImageCacheStats stats = cache.stats();
    body["commit"] = buildCommit();
    body["cache"] = {{"hits", stats.hits},       {"misses", stats.misses}, {"evictions", stats.evictions},
                     {"entries", stats.entries}, {"bytes", stats.bytes},   {"limit_bytes", stats.limitBytes}};
    if (workerInfo) {
        body["backend"] = workerInfo->backend;
        body["gl"] = {{"vendor", workerInfo->vendor}, {"renderer", workerInfo->renderer}, {"version", workerInfo->version},
                      {"max_samples", workerInfo->maxSamples}};
    }
    res.set_content(body.dump(), "application/json");
}

void HttpService::Impl::openApi(const httplib::Request&, httplib::Response& res) {
    res.set_content(documents.openApi, "application/json");
}

void HttpService::Impl::sceneSchema(const httplib::Request&, httplib::Response& res) {
    res.set_content(documents.sceneSchema, "application/schema+json");
}

void HttpService::Impl::scrapeMetrics(const httplib::Request&, httplib::Response& res) {
    MetricsSnapshot now;
    now.queuedJobs = queue.queuedJobs();
    now.busyWorkers = queue.busyWorkers();
    now.workers = queue.workerCount() + queue.referenceThreadCount();
    now.connections = connections.open();
    now.cache = cache.stats();
    now.meshes = meshes.stats();
    now.bodyBytesInFlight = bodyBytesInFlight.load();
    if (const auto workerInfo = queue.info()) {
        now.backend = workerInfo->backend;
        now.glRenderer = workerInfo->renderer;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(metrics.scrape(now), "text/plain; version=0.0.4; charset=utf-8");
}

// The playground page and its files (server/Playground.h): revalidated on
// every load, so a new binary's page is never mixed with an old script.
void HttpService::Impl::playground(const httplib::Request& req, httplib::Response& res) {
    const auto file = playgroundFile(req.path);
    if (!file) {
        answer(res, problem(404, req.path + " is not a file of the playground"));
        return;
    }
    res.set_header("ETag", file->etag);
    res.set_header("Cache-Control", "no-cache");
    res.set_header("Content-Security-Policy", kPlaygroundContentSecurityPolicy);
    if (ifNoneMatchMatches(req, file->etag)) {
        res.status = 304;
        return;
    }
    res.set_content(file->body.data(), file->body.size(), file->contentType);
}

}  // namespace phongd
