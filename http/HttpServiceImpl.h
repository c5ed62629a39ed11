#pragma once
// HttpService's state and the members that serve it, shared by the files of
// the service: HttpService.cpp (start, stop, httplib's hooks), RequestChecks.cpp,
// RequestLog.cpp, HttpConnections.cpp (the connection layer), RenderHandlers.cpp
// and ServiceHandlers.cpp (the routes' handlers, Routes.h).
#include "ApiDocuments.h"
#include "ConnectionGuard.h"
#include "ConnectionStream.h"
#include "Cors.h"
#include "HttpService.h"
#include "ImageCache.h"
#include "MeshStore.h"
#include "Metrics.h"
#include "Milliseconds.h"
#include "Problem.h"
#include "RenderQueue.h"
#include "RequestRecord.h"
#include "Routes.h"
#include "ServerCore.h"
#include "ServiceConfig.h"

#include <httplib.h>

#include <atomic>
#include <optional>
#include <string>

namespace phongd {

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

}  // namespace phongd
