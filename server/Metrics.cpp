#include "Metrics.h"

#include "BuildInfo.h"
#include "MetricLabels.h"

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
    prometheus::Counter& rejected =
        prometheus::BuildCounter().Name("phongd_rejected_total").Help("answers 503: busy, stopping or over a budget").Register(registry).Add({});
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
    prometheus::Family<prometheus::Gauge>& buildInfo =
        prometheus::BuildGauge().Name("phongd_build_info").Help("1, labelled with what the service was built from and renders on").Register(registry);
    std::once_flag buildInfoSet;
};

ServiceMetrics::ServiceMetrics() : m_impl(std::make_unique<Impl>()) {}

ServiceMetrics::~ServiceMetrics() = default;

void ServiceMetrics::countAnswer(const std::string& route, const std::string& method, int status) {
    // Every label from a closed set: a client's bytes never make a series.
    m_impl->requests.Add({{"route", route}, {"method", methodLabel(method)}, {"status", statusLabel(status)}})
        .Increment();
    // A probe's 503 says "send nothing here now"; it rejects no work.
    const bool probe = route == "/v1/ready" || route == "/v1/health";
    if (status == 503 && !probe) m_impl->rejected.Increment();
    if (status == 504) m_impl->deadlines.Increment();
}

void ServiceMetrics::countRender(double queuedMs, double renderMs, double encodeMs, long long triangles) {
    m_impl->queueSeconds.Observe(queuedMs / 1000.0);
    m_impl->renderSeconds.Observe(renderMs / 1000.0);
    m_impl->encodeSeconds.Observe(encodeMs / 1000.0);
    m_impl->triangles.Increment(static_cast<double>(triangles));
}

std::string ServiceMetrics::scrape(const MetricsSnapshot& now) {
    Impl& impl = *m_impl;
    impl.queueDepth.Set(now.queuedJobs);
    impl.workersBusy.Set(now.busyWorkers);
    impl.workers.Set(now.workers);
    impl.connections.Set(now.connections);
    // The backend is known once a worker has started, which is before the
    // service listens: the labels are set once, at the first scrape.
    std::call_once(impl.buildInfoSet, [&] {
        impl.buildInfo
            .Add({{"version", buildVersion()}, {"commit", buildCommit()}, {"backend", utf8Label(now.backend)},
                  {"gl_renderer", utf8Label(now.glRenderer)}})
            .Set(1);
    });
    return prometheus::TextSerializer().Serialize(impl.registry.Collect());
}

}  // namespace phongd
