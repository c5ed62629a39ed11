#include "Metrics.h"

#include "BuildInfo.h"
#include "MetricLabels.h"
#include "ProcessMetrics.h"

#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include <mutex>

namespace phongd {

namespace {

// Seconds, from a millisecond up: the textbook frame takes a few ms on
// llvmpipe, the default deadline is 10 s.
const prometheus::Histogram::BucketBoundaries kLatencyBuckets{0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                               0.1,    0.25,  0.5,    1.0,   2.5,  5.0,  10.0};

}  // namespace

struct ServiceMetrics::Impl {
    prometheus::Registry registry;
    prometheus::Family<prometheus::Counter>& requests =
        prometheus::BuildCounter().Name("phongd_http_requests_total").Help("HTTP answers by route, method and status").Register(registry);
    prometheus::Family<prometheus::Counter>& rejected =
        prometheus::BuildCounter().Name("phongd_rejected_total").Help("answers 503 by reason: busy, stopping or over a budget").Register(registry);
    prometheus::Counter& deadlines =
        prometheus::BuildCounter().Name("phongd_deadline_exceeded_total").Help("answers 504: past the render deadline").Register(registry).Add({});
    prometheus::Counter& triangles =
        prometheus::BuildCounter().Name("phongd_triangles_drawn_total").Help("tessellated triangles of the objects drawn by /v1/render").Register(registry).Add({});
    prometheus::Histogram& queueSeconds =
        prometheus::BuildHistogram().Name("phongd_queue_wait_seconds").Help("a /v1/render job's wait for a worker").Register(registry).Add({}, kLatencyBuckets);
    prometheus::Histogram& renderSeconds =
        prometheus::BuildHistogram().Name("phongd_render_seconds").Help("a /v1/render frame: draw and readback").Register(registry).Add({}, kLatencyBuckets);
    prometheus::Histogram& encodeSeconds =
        prometheus::BuildHistogram().Name("phongd_encode_seconds").Help("a /v1/render image's encoding").Register(registry).Add({}, kLatencyBuckets);
    prometheus::Gauge& queueDepth =
        prometheus::BuildGauge().Name("phongd_queue_depth").Help("jobs waiting for a worker").Register(registry).Add({});
    prometheus::Gauge& workersBusy =
        prometheus::BuildGauge().Name("phongd_workers_busy").Help("workers running a job").Register(registry).Add({});
    prometheus::Gauge& workers =
        prometheus::BuildGauge().Name("phongd_workers").Help("GL workers and reference threads").Register(registry).Add({});
    prometheus::Gauge& connections =
        prometheus::BuildGauge().Name("phongd_connections_open").Help("client connections open").Register(registry).Add({});
    prometheus::Gauge& bodyBytes =
        prometheus::BuildGauge().Name("phongd_request_body_bytes_in_flight").Help("request bodies being read or held, by Content-Length (--max-body-bytes-in-flight bounds it)").Register(registry).Add({});
    prometheus::Family<prometheus::Gauge>& buildInfo =
        prometheus::BuildGauge().Name("phongd_build_info").Help("1, labelled with what the service was built from and renders on").Register(registry);
    prometheus::Family<prometheus::Histogram>& requestSeconds =
        prometheus::BuildHistogram().Name("phongd_http_request_duration_seconds")
            .Help("a request from its first byte to its answer ready to write, by route and result").Register(registry);
    // The image cache's counts, copied from its own at each scrape.
    prometheus::Counter& cacheHits =
        prometheus::BuildCounter().Name("phongd_cache_hits_total").Help("renders answered from the image cache").Register(registry).Add({});
    prometheus::Counter& cacheMisses =
        prometheus::BuildCounter().Name("phongd_cache_misses_total").Help("cacheable renders not in the image cache").Register(registry).Add({});
    prometheus::Counter& cacheEvictions =
        prometheus::BuildCounter().Name("phongd_cache_evictions_total").Help("images dropped from the cache for room").Register(registry).Add({});
    prometheus::Gauge& cacheEntries =
        prometheus::BuildGauge().Name("phongd_cache_entries").Help("images in the cache").Register(registry).Add({});
    prometheus::Gauge& cacheBytes =
        prometheus::BuildGauge().Name("phongd_cache_bytes").Help("bytes of the images in the cache").Register(registry).Add({});
    // The uploaded meshes' counts (PUT /v1/meshes), copied from the store's own at each scrape.
    prometheus::Counter& meshUploads =
        prometheus::BuildCounter().Name("phongd_mesh_uploads_total").Help("meshes uploaded and stored (one already held is not counted)").Register(registry).Add({});
    prometheus::Counter& meshHits =
        prometheus::BuildCounter().Name("phongd_mesh_store_hits_total").Help("scene references to an uploaded mesh found in the store").Register(registry).Add({});
    prometheus::Counter& meshMisses =
        prometheus::BuildCounter().Name("phongd_mesh_store_misses_total").Help("scene references to a mesh not in the store (refused: unknown mesh)").Register(registry).Add({});
    prometheus::Counter& meshEvictions =
        prometheus::BuildCounter().Name("phongd_mesh_store_evictions_total").Help("uploaded meshes dropped for room").Register(registry).Add({});
    prometheus::Gauge& meshEntries =
        prometheus::BuildGauge().Name("phongd_mesh_store_entries").Help("uploaded meshes in the store").Register(registry).Add({});
    prometheus::Gauge& meshBytes =
        prometheus::BuildGauge().Name("phongd_mesh_store_bytes").Help("bytes of the uploaded meshes in the store (--mesh-store-bytes bounds it)").Register(registry).Add({});
    std::mutex scrapeMutex;  // one scrape at a time: the cache counters move by a difference
    std::once_flag buildInfoSet;
};

ServiceMetrics::ServiceMetrics() : m_impl(std::make_unique<Impl>()) {
    // Every reason from the start, at 0: a rate over a series that appears
    // only with its first rejection misses that rejection.
    for (const char* reason : {RejectReason::kQueueFull, RejectReason::kConnections, RejectReason::kThreads,
                               RejectReason::kBodyBudget, RejectReason::kOutOfMemory, RejectReason::kStopping,
                               RejectReason::kClientGone, RejectReason::kOther}) {
        m_impl->rejected.Add({{"reason", reason}});
    }
}

ServiceMetrics::~ServiceMetrics() = default;

void ServiceMetrics::countAnswer(const std::string& route, const std::string& method, int status) {
    // Every label from a closed set: a client's bytes never make a series.
    m_impl->requests.Add({{"route", route}, {"method", methodLabel(method)}, {"status", statusLabel(status)}})
        .Increment();
    if (status == 504) m_impl->deadlines.Increment();
}

void ServiceMetrics::countRejection(const std::string& route, const char* reason) {
    // A probe's 503 says "send nothing here now"; it rejects no work.
    if (route == "/v1/ready" || route == "/v1/health") return;
    m_impl->rejected.Add({{"reason", reason}}).Increment();
}

void ServiceMetrics::observeRequest(const std::string& route, const char* result, double seconds) {
    m_impl->requestSeconds.Add({{"route", route}, {"result", result}}, kLatencyBuckets).Observe(seconds);
}

void ServiceMetrics::countRender(double queuedMs, double renderMs, double encodeMs, long long triangles) {
    m_impl->queueSeconds.Observe(queuedMs / 1000.0);
    m_impl->renderSeconds.Observe(renderMs / 1000.0);
    m_impl->encodeSeconds.Observe(encodeMs / 1000.0);
    m_impl->triangles.Increment(static_cast<double>(triangles));
}

std::string ServiceMetrics::scrape(const MetricsSnapshot& now) {
    Impl& impl = *m_impl;
    std::lock_guard<std::mutex> lock(impl.scrapeMutex);
    impl.queueDepth.Set(now.queuedJobs);
    impl.workersBusy.Set(now.busyWorkers);
    impl.workers.Set(now.workers);
    impl.connections.Set(now.connections);
    impl.bodyBytes.Set(double(now.bodyBytesInFlight));
    const auto catchUp = [](prometheus::Counter& counter, std::uint64_t total) {
        if (double(total) > counter.Value()) counter.Increment(double(total) - counter.Value());
    };
    catchUp(impl.cacheHits, now.cache.hits);
    catchUp(impl.cacheMisses, now.cache.misses);
    catchUp(impl.cacheEvictions, now.cache.evictions);
    impl.cacheEntries.Set(double(now.cache.entries));
    impl.cacheBytes.Set(double(now.cache.bytes));
    catchUp(impl.meshUploads, now.meshes.uploads);
    catchUp(impl.meshHits, now.meshes.hits);
    catchUp(impl.meshMisses, now.meshes.misses);
    catchUp(impl.meshEvictions, now.meshes.evictions);
    impl.meshEntries.Set(double(now.meshes.entries));
    impl.meshBytes.Set(double(now.meshes.bytes));
    // The backend is known once a worker has started, which is before the
    // service listens: the labels are set once, at the first scrape.
    std::call_once(impl.buildInfoSet, [&] {
        impl.buildInfo
            .Add({{"version", buildVersion()}, {"commit", buildCommit()}, {"backend", utf8Label(now.backend)},
                  {"gl_renderer", utf8Label(now.glRenderer)}})
            .Set(1);
    });
    return prometheus::TextSerializer().Serialize(impl.registry.Collect()) + processMetricsText();
}

}  // namespace phongd
