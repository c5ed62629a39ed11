// POST /v1/render and POST /v1/compare: the scene parsed, checked, queued and
// awaited under the request's deadline, and the answer (or the cached image)
// written.
#include "Base64.h"
#include "BuildInfo.h"
#include "ComparisonJson.h"
#include "HttpProblem.h"
#include "HttpServiceImpl.h"
#include "ImageEncoder.h"
#include "LimitTable.h"
#include "Log.h"
#include "MultipartScene.h"
#include "OpenImageIOPlugin.h"
#include "PlanJson.h"
#include "RequestChecks.h"
#include "SceneParser.h"
#include "WorkBudget.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

namespace phongd {

namespace {

using nlohmann::json;

// Time kept back from a render's deadline for encoding its image: the encoders
// run at a few ns a pixel (docs/speed.md); 20 ns a pixel leaves room for EXR
// and a busy machine, and never more than a quarter of the deadline.
std::chrono::milliseconds encodeReserve(const ImageOptions& image, int deadlineMs) {
    const double pixels = double(image.width) * double(image.height);
    const auto reserve = static_cast<long long>(pixels * 20e-6);
    return std::chrono::milliseconds(std::min<long long>(reserve, deadlineMs / 4));
}

}  // namespace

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
    // With render.verify: the comparison is the loop's last frame's, as `phongd compare` answers it.
    if (outcome->verified) body["verify"] = verificationJson(*outcome->verified, outcome->maxError);
    const std::string heatmap = req.get_param_value("heatmap");
    if (heatmap == "1" || heatmap == "true") {
        const std::vector<std::uint8_t> png = heatmapPng(comparison);
        // api/Base64's encoder: the OpenImageIO plugin is not loaded for it.
        body["heatmap_png_base64"] =
            encodeBase64(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    }
    char timing[200];
    // Verified, render is every frame the loop drew.
    std::snprintf(timing, sizeof timing, "parse;dur=%.3f, queue;dur=%.3f, render;dur=%.3f, reference;dur=%.3f",
                  context.parseMs, outcome->queuedMs, outcome->verified ? outcome->verified->glMs : comparison.methodMs,
                  comparison.referenceMs);
    if (pastDeadline(res, context)) return;
    res.set_header("Server-Timing", timing);
    res.set_header("Cache-Control", "no-store");
    res.set_content(body.dump(), "application/json");
}

}  // namespace phongd
