#pragma once
// The service's figures for GET /metrics, in the Prometheus text format
// (docs/operations.md, "Metrics"), kept by prometheus-cpp's core library and
// written by its TextSerializer. Every count moves on the HTTP threads as a
// request ends; the gauges (queue depth, busy workers, connections) are read
// at each scrape from where they live.
//
// Threads: every member may be called from any thread.
#include "ImageCache.h"
#include "MeshStore.h"

#include <memory>
#include <string>

namespace phongd {

// What the service is at the moment of a scrape.
struct MetricsSnapshot {
    int queuedJobs = 0;
    int busyWorkers = 0;
    int workers = 0;  // GL workers and reference threads
    int connections = 0;
    std::size_t bodyBytesInFlight = 0;  // request bodies being read or held, by Content-Length
    std::string backend;     // empty until a worker has started
    std::string glRenderer;
    ImageCacheStats cache;   // the image cache's counts since the start
    MeshStoreStats meshes;   // the uploaded meshes' counts since the start
};

// What became of a request, for the duration histogram's "result" label: a
// closed set, so that the label can't grow with what clients send.
namespace RequestResult {
constexpr const char* kOk = "ok";                       // 1xx, 2xx and 3xx but 304, rendered or answered
constexpr const char* kCacheHit = "cache_hit";          // a render answered from the image cache
constexpr const char* kNotModified = "not_modified";    // 304: the client's copy is current
constexpr const char* kClientError = "client_error";    // 4xx
constexpr const char* kServerError = "server_error";    // 5xx
}  // namespace RequestResult

// Why a request was answered 503, for phongd_rejected_total's "reason"
// label: a closed set, the same in docs/operations.md.
namespace RejectReason {
constexpr const char* kQueueFull = "queue_full";            // every worker busy and the queue full
constexpr const char* kConnections = "connections";         // no room for another connection
constexpr const char* kThreads = "threads";                 // no thread could start for a connection
constexpr const char* kBodyBudget = "body_budget";          // the bodies in flight are at their budget
constexpr const char* kOutOfMemory = "out_of_memory";       // the renderer ran out of memory
constexpr const char* kStopping = "stopping";               // cancelled or refused by a shutdown
constexpr const char* kClientGone = "client_gone";          // the client left; its job was cancelled
constexpr const char* kOther = "other";
}  // namespace RejectReason

class ServiceMetrics {
public:
    ServiceMetrics();
    ~ServiceMetrics();
    ServiceMetrics(const ServiceMetrics&) = delete;
    ServiceMetrics& operator=(const ServiceMetrics&) = delete;

    // One answer, as it is written. route: one of the service's paths, or
    // "other" for any path it does not serve (so that a scan of random paths
    // cannot grow the label set); status 504 also counts a deadline passed.
    void countAnswer(const std::string& route, const std::string& method, int status);
    // A 503, by why (RejectReason); the probes' 503s (/v1/ready, /v1/health)
    // reject no work and are not counted.
    void countRejection(const std::string& route, const char* reason);
    // One request's time from its first byte to its answer ready to write,
    // by route and RequestResult.
    void observeRequest(const std::string& route, const char* result, double seconds);
    // One image rendered and encoded for /v1/render (cache hits and failures
    // are not renders).
    void countRender(double queuedMs, double renderMs, double encodeMs, long long triangles);
    // The whole exposition, the gauges set from the snapshot first.
    std::string scrape(const MetricsSnapshot& now);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace phongd
