#pragma once
// The service's figures for GET /metrics, in the Prometheus text format
// (docs/operations.md, "Metrics"), kept by prometheus-cpp's core library and
// written by its TextSerializer. Every count moves on the HTTP threads as a
// request ends; the gauges (queue depth, busy workers, connections) are read
// at each scrape from where they live.
//
// Threads: every member may be called from any thread.
#include <memory>
#include <string>

namespace phongd {

// What the service is at the moment of a scrape.
struct MetricsSnapshot {
    int queuedJobs = 0;
    int busyWorkers = 0;
    int workers = 0;  // GL workers and reference threads
    int connections = 0;
    std::string backend;     // empty until a worker has started
    std::string glRenderer;
};

class ServiceMetrics {
public:
    ServiceMetrics();
    ~ServiceMetrics();
    ServiceMetrics(const ServiceMetrics&) = delete;
    ServiceMetrics& operator=(const ServiceMetrics&) = delete;

    // One answer, as it is written. route: one of the service's paths, or
    // "other" for any path it does not serve (so that a scan of random paths
    // cannot grow the label set); status 503 also counts a rejection (except
    // from the probes /v1/ready and /v1/health), 504 a deadline passed.
    void countAnswer(const std::string& route, const std::string& method, int status);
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
