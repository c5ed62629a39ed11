#include "HttpService.h"

#include "ComparisonJson.h"
#include "ImageEncoder.h"
#include "Log.h"
#include "Milliseconds.h"
#include "OpenImageIOPlugin.h"
#include "PlanJson.h"
#include "Problem.h"
#include "SceneParser.h"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <optional>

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

// The HTTP thread that read a request's headers also runs its handler and its
// log line, so the arrival time can travel in a thread-local. It is cleared
// after each log line: a request httplib refuses before routing (a malformed
// request line, too many headers) has no start time, rather than a stale one.
thread_local std::optional<SteadyClock::time_point> t_requestStart;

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

// The answer to a body declared over the limit, before it is read or invited.
void answerBodyOverLimit(httplib::Response& res, std::size_t limit) {
    answer(res, problem(413, "the body is over the limit of " + std::to_string(limit) + " bytes"));
}

// glMaxSamples: the driver's GL_MAX_SAMPLES where a worker has reported it:
// the limit in force is the smaller of it and the configured one.
json limitsJson(const ServiceConfig& config, std::optional<int> glMaxSamples) {
    const Limits& l = config.limits;
    const int maxSamples = glMaxSamples ? std::min(l.maxSamples, *glMaxSamples) : l.maxSamples;
    return {{"max_body_bytes", config.maxBodyBytes}, {"max_json_depth", l.maxJsonDepth},
            {"max_width", l.maxWidth}, {"max_height", l.maxHeight}, {"max_pixels", l.maxPixels},
            {"max_objects", l.maxObjects}, {"max_triangles", l.maxTriangles},
            {"max_mesh_vertices", l.maxMeshVertices}, {"max_lights", l.maxLights},
            {"max_samples", maxSamples}, {"max_tessellation_level", l.maxTessellationLevel},
            {"render_deadline_ms", config.renderDeadlineMs}, {"queue_capacity", config.queueCapacity},
            {"read_timeout_s", config.readTimeoutSeconds}, {"write_timeout_s", config.writeTimeoutSeconds},
            {"keep_alive_timeout_s", config.keepAliveTimeoutSeconds},
            {"keep_alive_max_requests", config.keepAliveMaxRequests}};
}

}  // namespace

struct HttpService::Impl {
    Impl(const ServiceConfig& c, RenderQueue& q) : config(c), queue(q) {}

    // What a job's request leaves for its answer.
    struct JobContext {
        double parseMs = 0.0;
        ImageOptions image;
    };

    void install();
    // Parses, checks, queues and waits; answers every failure itself (and
    // returns nullopt), so the callers only write a success.
    std::optional<RenderOutcome> execute(const httplib::Request& req, httplib::Response& res, JobKind kind,
                                         JobContext& context);
    void render(const httplib::Request& req, httplib::Response& res);
    void compare(const httplib::Request& req, httplib::Response& res);
    httplib::Server::HandlerResponse checkRequest(const httplib::Request& req, httplib::Response& res);
    void logRequest(const httplib::Request& req, const httplib::Response& res);

    ServiceConfig config;
    RenderQueue& queue;
    httplib::Server server;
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

void HttpService::stop() { m_impl->server.stop(); }

// Checks made on the headers alone, before any body is read or any route runs.
httplib::Server::HandlerResponse HttpService::Impl::checkRequest(const httplib::Request& req,
                                                                 httplib::Response& res) {
    t_requestStart = SteadyClock::now();
    res.set_header("X-Request-Id", requestIdFor(req));
    const bool chunked = req.has_header("Transfer-Encoding");
    const std::size_t lengths = req.get_header_value_count("Content-Length");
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
    if (req.method == "POST" && lengths == 0) {
        answer(res, problem(411, "a POST must carry Content-Length"));
        return httplib::Server::HandlerResponse::Handled;
    }
    if (declaresBodyOver(req, config.maxBodyBytes)) {
        answerBodyOverLimit(res, config.maxBodyBytes);
        return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
}

void HttpService::Impl::logRequest(const httplib::Request& req, const httplib::Response& res) {
    json fields = {{"msg", "request"},
                   {"id", res.get_header_value("X-Request-Id")},
                   {"method", req.method},
                   {"path", req.path},
                   {"status", res.status},
                   {"bytes", res.body.size()},
                   {"ms", t_requestStart ? json(millisecondsBetween(*t_requestStart, SteadyClock::now())) : json(nullptr)},
                   {"peer", req.remote_addr}};
    t_requestStart.reset();
    if (res.has_header("Server-Timing")) fields["timing"] = res.get_header_value("Server-Timing");
    logEvent(res.status >= 500 ? LogLevel::Warning : LogLevel::Info, std::move(fields));
}

std::optional<RenderOutcome> HttpService::Impl::execute(const httplib::Request& req, httplib::Response& res,
                                                       JobKind kind, JobContext& context) {
    const SteadyClock::time_point arrival = SteadyClock::now();
    const SteadyClock::time_point deadline =
        t_requestStart.value_or(arrival) + std::chrono::milliseconds(config.renderDeadlineMs);
    if (!isJsonContentType(req.get_header_value("Content-Type"))) {
        answer(res, problem(415, "the body must be a scene as application/json"));
        return std::nullopt;
    }

    ParseResult parsed = parseScene(req.body, config.limits);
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
    auto submitted = queue.submit(std::move(*parsed.scene), deadline, kind);
    if (!submitted) {
        res.set_header("Retry-After", "1");
        answer(res, problem(503, "every render worker is busy and the queue is full", "urn:phongd:problem:busy"));
        return std::nullopt;
    }
    if (submitted->wait_until(deadline) != std::future_status::ready) {
        answer(res, problem(504, "the render did not finish within " + std::to_string(config.renderDeadlineMs) + " ms",
                            "urn:phongd:problem:deadline"));
        return std::nullopt;
    }
    RenderOutcome outcome = submitted->get();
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
        res.set_header("Retry-After", "5");
        answer(res, problem(503, "the renderer is out of memory; retry later or ask for a smaller image"));
        return std::nullopt;
    case RenderOutcome::Status::Expired:
        answer(res, problem(504, "the render passed its deadline of " + std::to_string(config.renderDeadlineMs) + " ms",
                            "urn:phongd:problem:deadline"));
        return std::nullopt;
    case RenderOutcome::Status::Failed:
        logEvent(LogLevel::Error, {{"msg", "render failed"}, {"detail", outcome.detail}});
        answer(res, problem(500, "the render failed"));
        return std::nullopt;
    }
    return std::nullopt;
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
    char timing[200];
    // render includes plan: the planner runs at the start of the frame.
    std::snprintf(timing, sizeof timing,
                  "parse;dur=%.3f, queue;dur=%.3f, plan;dur=%.3f, render;dur=%.3f, encode;dur=%.3f", context.parseMs,
                  outcome->queuedMs, outcome->plan ? outcome->plan->planningMs : 0.0,
                  outcome->timings.drawMs + outcome->timings.readbackMs,
                  millisecondsBetween(encodeStart, SteadyClock::now()));
    res.set_header("Server-Timing", timing);
    res.set_header("Cache-Control", "no-store");
    if (outcome->plan) {
        res.set_header("Phongd-Plan", outcome->plan->header());
        if (const std::string warning = planWarning(*outcome->plan); !warning.empty()) {
            res.set_header("Phongd-Warning", warning);
        }
    }
    res.status = 200;
    res.set_content(reinterpret_cast<const char*>(encoded.bytes.data()), encoded.bytes.size(), encoded.contentType);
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
        body["heatmap_png_base64"] =
            base64WithOpenImageIO(png.data(), png.size());
    }
    char timing[200];
    std::snprintf(timing, sizeof timing, "parse;dur=%.3f, queue;dur=%.3f, render;dur=%.3f, reference;dur=%.3f",
                  context.parseMs, outcome->queuedMs, comparison.methodMs, comparison.referenceMs);
    res.set_header("Server-Timing", timing);
    res.set_header("Cache-Control", "no-store");
    res.set_content(body.dump(), "application/json");
}

void HttpService::Impl::install() {
    server.new_task_queue = [threads = config.httpThreads] {
        return new httplib::ThreadPool(static_cast<std::size_t>(std::max(threads, 1)));
    };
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
        if (!declaresBodyOver(req, config.maxBodyBytes)) return 100;
        t_requestStart = SteadyClock::now();
        res.set_header("X-Request-Id", requestIdFor(req));
        answerBodyOverLimit(res, config.maxBodyBytes);
        return 413;
    });
    // Any error answer without a body of ours (httplib's own 400, 404, 413, 431 …)
    // becomes a problem document too.
    server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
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
    server.set_logger([this](const httplib::Request& req, const httplib::Response& res) { logRequest(req, res); });

    server.Post("/v1/render", [this](const httplib::Request& req, httplib::Response& res) { render(req, res); });
    server.Post("/v1/compare", [this](const httplib::Request& req, httplib::Response& res) { compare(req, res); });
    server.Get("/v1/health", [](const httplib::Request&, httplib::Response& res) {
        res.set_content(R"({"status":"ok"})", "application/json");
    });
    server.Get("/v1/ready", [this](const httplib::Request&, httplib::Response& res) {
        if (queue.ready()) {
            res.set_content(R"({"status":"ready"})", "application/json");
        } else {
            res.set_header("Retry-After", "1");
            answer(res, problem(503, "the render workers are still starting"));
        }
    });
    server.Get("/v1/info", [this](const httplib::Request&, httplib::Response& res) {
        const auto info = queue.info();
        json body = {{"name", "phongd"}, {"version", PHONGD_VERSION}, {"workers", queue.workerCount()},
                     {"limits", limitsJson(config, info ? std::optional<int>(info->maxSamples) : std::nullopt)}};
        if (info) {
            body["backend"] = info->backend;
            body["gl"] = {{"vendor", info->vendor}, {"renderer", info->renderer}, {"version", info->version},
                          {"max_samples", info->maxSamples}};
        }
        res.set_content(body.dump(), "application/json");
    });
}

}  // namespace phongd
