// GET /metrics on the real `phongd serve`: the Prometheus text format, and
// counts that move by exactly what the client did. The image cache is off
// (--cache-bytes 0) so that every render of the same scene is drawn.
#include "ServerProcess.h"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace phongd {
namespace {

using test::HttpAnswer;
using test::ServerProcess;

const std::string& kSphereScene = test::textbookSphereScene();

// One sample line of the exposition: name{label="value",...} number.
struct Sample {
    std::string name;
    std::map<std::string, std::string> labels;
    double value = 0.0;
};

std::vector<Sample> parseExposition(const std::string& text) {
    std::vector<Sample> samples;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.empty() || line[0] == '#') continue;
        Sample sample;
        const std::size_t brace = line.find('{');
        const std::size_t space = line.rfind(' ');
        if (space == std::string::npos) continue;
        if (brace != std::string::npos && brace < space) {
            sample.name = line.substr(0, brace);
            const std::size_t close = line.rfind('}');
            std::string labels = line.substr(brace + 1, close - brace - 1);
            for (std::size_t at = 0; at < labels.size();) {
                const std::size_t eq = labels.find("=\"", at);
                const std::size_t end = labels.find('"', eq + 2);
                sample.labels[labels.substr(at, eq - at)] = labels.substr(eq + 2, end - eq - 2);
                at = end + 2;  // past '",'
            }
        } else {
            sample.name = line.substr(0, space);
        }
        sample.value = std::stod(line.substr(space + 1));
        samples.push_back(std::move(sample));
    }
    return samples;
}

// The sum of the samples with this name whose labels include these.
double valueOf(const std::vector<Sample>& samples, const std::string& name,
               const std::map<std::string, std::string>& labels = {}) {
    double sum = 0.0;
    for (const Sample& sample : samples) {
        if (sample.name != name) continue;
        bool match = true;
        for (const auto& [key, value] : labels) {
            const auto it = sample.labels.find(key);
            match = match && it != sample.labels.end() && it->second == value;
        }
        if (match) sum += sample.value;
    }
    return sum;
}

std::vector<Sample> scrape(const ServerProcess& server) {
    const HttpAnswer answer = server.curl({server.url("/metrics")});
    EXPECT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.header("content-type").rfind("text/plain; version=0.0.4", 0), 0u) << answer.header("content-type");
    return parseExposition(answer.body);
}

HttpAnswer postRender(const ServerProcess& server, const std::string& scene) {
    return server.curl({"--max-time", "60", "-X", "POST", "-H", "Content-Type: application/json", "--data-binary",
                        scene, server.url("/v1/render")});
}

TEST(MetricsGLTest, RendersMoveEveryCountByExactlyTheirNumber) {
    ServerProcess server({"--cache-bytes", "0"});
    const std::vector<Sample> before = scrape(server);
    EXPECT_EQ(valueOf(before, "phongd_build_info"), 1.0);
    bool labelled = false;
    for (const Sample& s : before) {
        if (s.name == "phongd_build_info") {
            labelled = s.labels.count("backend") && !s.labels.at("backend").empty() && s.labels.count("commit") &&
                       !s.labels.at("commit").empty();
        }
    }
    EXPECT_TRUE(labelled) << "phongd_build_info names its backend and commit";
    EXPECT_GE(valueOf(before, "phongd_workers"), 1.0);

    const std::map<std::string, std::string> rendered{{"route", "/v1/render"}, {"method", "POST"}, {"status", "200"}};
    ASSERT_EQ(postRender(server, kSphereScene).status, 200);
    const std::vector<Sample> afterOne = scrape(server);
    const double trianglesPerFrame =
        valueOf(afterOne, "phongd_triangles_drawn_total") - valueOf(before, "phongd_triangles_drawn_total");
    EXPECT_GT(trianglesPerFrame, 100.0) << "a tessellated sphere";

    constexpr int kRenders = 7;
    for (int i = 0; i < kRenders; ++i) ASSERT_EQ(postRender(server, kSphereScene).status, 200);
    // A request the service does not route, and a bad scene: counted under their own labels.
    EXPECT_EQ(server.curl({server.url("/no/such/path")}).status, 404);
    EXPECT_EQ(postRender(server, "{\"objects\": 3}").status, 422);
    const std::vector<Sample> after = scrape(server);

    auto moved = [&](const std::string& name, const std::map<std::string, std::string>& labels = {}) {
        return valueOf(after, name, labels) - valueOf(afterOne, name, labels);
    };
    EXPECT_EQ(moved("phongd_http_requests_total", rendered), kRenders);
    for (const char* histogram : {"phongd_queue_wait_seconds_count", "phongd_render_seconds_count",
                                  "phongd_encode_seconds_count"}) {
        EXPECT_EQ(moved(histogram), kRenders) << histogram;
        // The +Inf bucket holds every observation.
        EXPECT_EQ(valueOf(after, histogram), valueOf(after, std::string(histogram).replace(
                                                                  std::string(histogram).rfind("_count"), 6, "_bucket"),
                                                     {{"le", "+Inf"}}))
            << histogram;
    }
    EXPECT_GT(moved("phongd_render_seconds_sum"), 0.0);
    EXPECT_EQ(moved("phongd_triangles_drawn_total"), kRenders * trianglesPerFrame);
    EXPECT_EQ(moved("phongd_http_requests_total", {{"route", "other"}, {"status", "404"}}), 1);
    EXPECT_EQ(moved("phongd_http_requests_total", {{"route", "/v1/render"}, {"status", "422"}}), 1);
    // The scrape between counts itself once.
    EXPECT_EQ(moved("phongd_http_requests_total", {{"route", "/metrics"}, {"status", "200"}}), 1);
    EXPECT_EQ(moved("phongd_rejected_total"), 0);
    // Every reason is a series from the start, at 0, so that a rate sees the first.
    for (const char* reason : {"queue_full", "body_budget", "connections", "threads", "out_of_memory", "stopping",
                               "client_gone", "other"}) {
        bool present = false;
        for (const Sample& sample : before) {
            present = present || (sample.name == "phongd_rejected_total" && sample.labels.count("reason") &&
                                  sample.labels.at("reason") == reason);
        }
        EXPECT_TRUE(present) << reason;
    }
    EXPECT_EQ(moved("phongd_deadline_exceeded_total"), 0);
    EXPECT_EQ(valueOf(after, "phongd_queue_depth"), 0);
    EXPECT_EQ(valueOf(after, "phongd_workers_busy"), 0);
}

TEST(MetricsGLTest, APastDeadlineIsCountedAs504) {
    ServerProcess server({"--workers", "1", "--deadline-ms", "1", "--cache-bytes", "0"});
    const std::vector<Sample> before = scrape(server);
    EXPECT_EQ(postRender(server, kSphereScene).status, 504);
    const std::vector<Sample> after = scrape(server);
    EXPECT_EQ(valueOf(after, "phongd_deadline_exceeded_total") - valueOf(before, "phongd_deadline_exceeded_total"), 1);
    EXPECT_EQ(valueOf(after, "phongd_http_requests_total", {{"route", "/v1/render"}, {"status", "504"}}), 1);
    EXPECT_EQ(valueOf(after, "phongd_render_seconds_count"), 0) << "a 504 is not a render";
}

// Minutes of ray casting on one thread: a job only a cancel ends early.
const std::string kLongReference = R"({"image": {"width": 1024, "height": 1024},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference", "reference_samples": 16}})";

TEST(MetricsGLTest, AFullQueueShowsInTheGaugesAndTheRejections) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--queue", "1", "--deadline-ms", "600000"});
    const std::string request = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
                                std::to_string(kLongReference.size()) + "\r\n\r\n" + kLongReference;
    std::vector<int> clients;
    std::vector<Sample> busy;
    for (int i = 0; i < 2; ++i) {  // the first runs, the second waits: the queue is full
        const int fd = server.connectSocket(20000);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(send(fd, request.data(), request.size(), MSG_NOSIGNAL), static_cast<ssize_t>(request.size()));
        clients.push_back(fd);
        for (int tries = 0; tries < 200; ++tries) {
            busy = scrape(server);
            if (valueOf(busy, "phongd_workers_busy") == 1 && valueOf(busy, "phongd_queue_depth") == i) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
    EXPECT_EQ(valueOf(busy, "phongd_workers_busy"), 1);
    EXPECT_EQ(valueOf(busy, "phongd_queue_depth"), 1);
    EXPECT_GE(valueOf(busy, "phongd_connections_open"), 3) << "two renders and the scrape";

    EXPECT_EQ(postRender(server, kLongReference).status, 503);
    const std::vector<Sample> after = scrape(server);
    EXPECT_EQ(valueOf(after, "phongd_rejected_total") - valueOf(busy, "phongd_rejected_total"), 1);
    EXPECT_EQ(valueOf(after, "phongd_rejected_total", {{"reason", "queue_full"}}) -
                  valueOf(busy, "phongd_rejected_total", {{"reason", "queue_full"}}),
              1)
        << "the rejection says why";
    EXPECT_EQ(valueOf(after, "phongd_http_requests_total", {{"route", "/v1/render"}, {"status", "503"}}), 1);
    for (int fd : clients) close(fd);  // both leave, both jobs are cancelled
}

// --- The process, every request's time, the cache, tracing ---

TEST(MetricsGLTest, TheProcessFiguresAreTheProcesss) {
    ServerProcess server({"--workers", "1"});
    const std::vector<Sample> before = scrape(server);
    EXPECT_GT(valueOf(before, "process_cpu_seconds_total"), 0.0) << "starting a GL context takes CPU";
    const double resident = valueOf(before, "process_resident_memory_bytes");
    const double fromProc = double(server.residentKiB()) * 1024.0;
    // Read a moment apart, by the server and by the test: within a quarter.
    EXPECT_NEAR(resident, fromProc, fromProc * 0.25) << "process_resident_memory_bytes against /proc's VmRSS";
    EXPECT_GE(valueOf(before, "process_virtual_memory_bytes"), resident);
    EXPECT_GE(valueOf(before, "process_max_fds"), valueOf(before, "process_open_fds"));
    EXPECT_GE(valueOf(before, "process_threads"), 2.0) << "the accepting thread and a worker at least";
    const double started = valueOf(before, "process_start_time_seconds");
    const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    EXPECT_LT(now - started, 300.0) << "the server started with this test";
    EXPECT_GE(now - started, -5.0);

    // Each connection holds a descriptor: five idle ones show (waited for,
    // bounded: each is accepted on the server's own time).
    const double open = valueOf(before, "process_open_fds");
    std::vector<int> idle;
    for (int i = 0; i < 5; ++i) idle.push_back(server.connectSocket(20000));
    double opened = 0;
    for (int tries = 0; tries < 200 && opened < 5; ++tries) {
        opened = valueOf(scrape(server), "process_open_fds") - open;
        if (opened < 5) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_GE(opened, 5.0);
    for (int fd : idle) close(fd);
}

TEST(MetricsGLTest, EveryRequestIsTimedWithWhatBecameOfIt) {
    ServerProcess server({"--workers", "1"});  // the image cache on (the default)
    const std::vector<Sample> before = scrape(server);
    const HttpAnswer first = postRender(server, kSphereScene);  // rendered: a miss
    ASSERT_EQ(first.status, 200);
    ASSERT_EQ(postRender(server, kSphereScene).status, 200);  // from the cache
    const HttpAnswer notModified =
        server.curl({"-X", "POST", "-H", "Content-Type: application/json", "-H", "If-None-Match: " + first.header("etag"),
                     "--data-binary", kSphereScene, server.url("/v1/render")});
    ASSERT_EQ(notModified.status, 304);
    EXPECT_EQ(postRender(server, "{\"objects\": 3}").status, 422);
    const HttpAnswer compared = server.curl({"-X", "POST", "-H", "Content-Type: application/json", "--data-binary",
                                             R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]})",
                                             server.url("/v1/compare")});
    ASSERT_EQ(compared.status, 200) << compared.body;
    const std::vector<Sample> after = scrape(server);

    const auto timed = [&](const std::string& route, const std::string& result) {
        const std::map<std::string, std::string> labels{{"route", route}, {"result", result}};
        return valueOf(after, "phongd_http_request_duration_seconds_count", labels) -
               valueOf(before, "phongd_http_request_duration_seconds_count", labels);
    };
    EXPECT_EQ(timed("/v1/render", "ok"), 1);
    EXPECT_EQ(timed("/v1/render", "cache_hit"), 1);
    EXPECT_EQ(timed("/v1/render", "not_modified"), 1);
    EXPECT_EQ(timed("/v1/render", "client_error"), 1);
    EXPECT_EQ(timed("/v1/compare", "ok"), 1);
    EXPECT_EQ(timed("/metrics", "ok"), 1) << "the first scrape, timed before the second";
    EXPECT_GT(valueOf(after, "phongd_http_request_duration_seconds_sum", {{"route", "/v1/compare"}}), 0.0);
    EXPECT_EQ(valueOf(after, "phongd_http_request_duration_seconds_bucket", {{"route", "/v1/render"}, {"le", "+Inf"}}),
              valueOf(after, "phongd_http_request_duration_seconds_count", {{"route", "/v1/render"}}));
    // The render histograms still count the one render alone.
    EXPECT_EQ(valueOf(after, "phongd_render_seconds_count") - valueOf(before, "phongd_render_seconds_count"), 1);

    // The cache's own counts, as /v1/info has them.
    EXPECT_EQ(valueOf(after, "phongd_cache_hits_total") - valueOf(before, "phongd_cache_hits_total"), 1);
    EXPECT_EQ(valueOf(after, "phongd_cache_misses_total") - valueOf(before, "phongd_cache_misses_total"), 1);
    EXPECT_EQ(valueOf(after, "phongd_cache_entries"), 1);
    EXPECT_GT(valueOf(after, "phongd_cache_bytes"), 1000.0) << "a 512×512 PNG";
    const std::string info = server.curl({server.url("/v1/info")}).body;
    EXPECT_NE(info.find("\"hits\":1"), std::string::npos) << info;
}

TEST(MetricsGLTest, ATraceparentIsCarriedOnAndLogged) {
    ServerProcess server({"--workers", "1"});
    const std::string trace = "4bf92f3577b34da6a3ce929d0e0e4736";
    const std::string parent = "00f067aa0ba902b7";
    const HttpAnswer traced = server.curl({"-H", "traceparent: 00-" + trace + "-" + parent + "-01", "-H",
                                           "X-Request-Id: traced-1", server.url("/v1/health")});
    ASSERT_EQ(traced.status, 200);
    const std::string answered = traced.header("traceparent");
    ASSERT_EQ(answered.size(), 55u) << answered;
    EXPECT_EQ(answered.substr(0, 36), "00-" + trace + "-") << "the caller's trace goes on";
    const std::string span = answered.substr(36, 16);
    EXPECT_NE(span, parent) << "phongd's span is its own";
    EXPECT_EQ(span.find_first_not_of("0123456789abcdef"), std::string::npos) << span;
    EXPECT_EQ(answered.substr(52), "-01") << "the flags are kept";
    const std::string line = server.logLineWith("\"id\":\"traced-1\"");
    EXPECT_NE(line.find("\"trace_id\":\"" + trace + "\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"parent_id\":\"" + parent + "\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"span_id\":\"" + span + "\""), std::string::npos) << line;

    // Not a traceparent (upper case, an all-zero trace, a short one, version ff): ignored.
    for (const std::string& invalid : {"00-" + std::string("4BF92F3577B34DA6A3CE929D0E0E4736") + "-" + parent + "-01",
                                       "00-" + std::string(32, '0') + "-" + parent + "-01",
                                       "00-" + trace + "-" + parent.substr(1) + "-01",
                                       "ff-" + trace + "-" + parent + "-01"}) {
        const HttpAnswer ignored =
            server.curl({"-H", "traceparent: " + invalid, "-H", "X-Request-Id: untraced-1", server.url("/v1/health")});
        EXPECT_EQ(ignored.status, 200);
        EXPECT_FALSE(ignored.hasHeader("traceparent")) << invalid;
    }
    const std::string untraced = server.logLineWith("\"id\":\"untraced-1\"");
    ASSERT_FALSE(untraced.empty());
    EXPECT_EQ(untraced.find("trace_id"), std::string::npos) << untraced;
}

}  // namespace
}  // namespace phongd
