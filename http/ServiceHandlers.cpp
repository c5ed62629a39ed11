// The routes besides render and compare: mesh upload, health, readiness,
// info, the API documents, metrics and the playground.
#include "BuildInfo.h"
#include "HttpProblem.h"
#include "HttpServiceImpl.h"
#include "LimitTable.h"
#include "MeshUpload.h"
#include "Playground.h"
#include "RequestChecks.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#ifndef PHONGD_VERSION
#define PHONGD_VERSION "unknown"
#endif

namespace phongd {

namespace {

using nlohmann::json;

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

// The playground page and its files (http/Playground.h): revalidated on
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
