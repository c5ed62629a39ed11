#include "RequestChecks.h"

#include "HttpProblem.h"
#include "HttpServiceImpl.h"
#include "RequestRecord.h"
#include "TraceContext.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>

namespace phongd {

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

bool isJsonContentType(const std::string& value) {
    std::string type = value.substr(0, value.find(';'));
    type.erase(0, type.find_first_not_of(" \t"));
    type.erase(type.find_last_not_of(" \t") + 1);
    std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return type == "application/json";
}

bool declaresBodyOver(const httplib::Request& req, std::size_t limit) {
    const std::string length = req.get_header_value("Content-Length");
    if (length.empty() || length.find_first_not_of("0123456789") != std::string::npos) return false;  // httplib's 400
    if (length.size() > 19) return true;  // past any 64-bit count
    return std::stoull(length) > limit;
}

std::size_t declaredLength(const httplib::Request& req) {
    const std::string length = req.get_header_value("Content-Length");
    if (length.empty() || length.size() > 19 || length.find_first_not_of("0123456789") != std::string::npos) return 0;
    return static_cast<std::size_t>(std::stoull(length));
}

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

bool isContinueExpectation(std::string value) {
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    std::transform(value.begin(), value.end(), value.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return value == "100-continue";
}

bool isAnyEtag(const httplib::Request& req) {
    std::string value = req.get_header_value("If-None-Match");
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    return req.has_header("If-None-Match") && value == "*";
}

void answerBodyOverLimit(httplib::Response& res, std::size_t limit) {
    answer(res, problem(413, "the body is over the limit of " + std::to_string(limit) + " bytes"));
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

}  // namespace phongd
