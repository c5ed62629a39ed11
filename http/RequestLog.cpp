// The request log and the request metrics: one line per request, written once
// its answer is sent (RequestRecord.h says why then).
#include "HttpProblem.h"
#include "HttpServiceImpl.h"
#include "Log.h"
#include "TraceContext.h"

#include <nlohmann/json.hpp>

namespace phongd {
namespace {

// Every byte of text onto the stream, or false at its first failed write.
bool writeAll(httplib::Stream& stream, const std::string& text) {
    std::size_t offset = 0;
    while (offset < text.size()) {
        const ssize_t written = stream.write(text.data() + offset, text.size() - offset);
        if (written < 0) return false;
        offset += static_cast<std::size_t>(written);
    }
    return true;
}

}  // namespace

using nlohmann::json;

// httplib's logger, called just before the answer is written: the line is
// kept, and written by finishRequest once the answer has been sent.
void HttpService::Impl::logRequest(const httplib::Request& req, const httplib::Response& res) {
    const Route* route = routeFor(req.path);
    const std::string routeLabel = route ? route->match : "other";
    metrics.countAnswer(routeLabel, req.method, res.status);
    if (res.status == 503) metrics.countRejection(routeLabel, t_request ? t_request->rejection : RejectReason::kOther);
    if (t_request) {
        const char* result = res.status == 304   ? RequestResult::kNotModified
                             : res.status >= 500 ? RequestResult::kServerError
                             : res.status >= 400 ? RequestResult::kClientError
                             : t_request->cacheHit ? RequestResult::kCacheHit
                                                   : RequestResult::kOk;
        metrics.observeRequest(routeLabel, result, millisecondsBetween(t_request->start, SteadyClock::now()) / 1000.0);
    }
    json fields = {{"msg", "request"},
                   {"id", res.get_header_value("X-Request-Id")},
                   {"method", req.method},
                   {"path", req.path},
                   {"status", res.status},
                   {"bytes", res.body.size()},
                   {"peer", req.remote_addr}};
    if (res.has_header("Server-Timing")) fields["timing"] = res.get_header_value("Server-Timing");
    // The caller's trace and span, and ours (checkRequest answered with it).
    if (const auto caller = parseTraceParent(req.get_header_value("traceparent"))) {
        fields["trace_id"] = caller->traceId;
        fields["parent_id"] = caller->parentId;
        const std::string ours = res.get_header_value("traceparent");
        if (ours.size() >= 52) fields["span_id"] = ours.substr(36, 16);
    }
    if (!t_request) {
        logEvent(res.status >= 500 ? LogLevel::Warning : LogLevel::Info, std::move(fields));
        return;
    }
    if (t_request->clientGone) fields["status"] = 499;  // nginx's word for it: nobody is there to read it
    t_request->closes = res.get_header_value("Connection") == "close";
    t_request->line = std::move(fields);
}

void HttpService::Impl::finishRequest(RequestRecord& record, ConnectionStream& stream, bool sent,
                                      const std::string& peer) {
    json line;
    if (record.line) {
        line = std::move(*record.line);
    } else {
        if (stream.bytesOfRequest() == 0) return;  // the connection closed between requests
        // The request began and httplib wrote no answer: its deadline passed
        // while its head was read, or its first line was too long to parse.
        const bool bareLineFeed = stream.bareLineFeed();
        const bool tooLong = !bareLineFeed && !stream.requestLineEnded() && !stream.deadlinePassed();
        const Problem p = bareLineFeed ? problem(400, "the request's head must end its lines with CR LF, not LF alone")
                          : tooLong    ? problem(414, "the request line is too long")
                                       : problem(408, "the request was not received within " +
                                                          std::to_string(config.requestTimeoutMs) + " ms");
        if (stream.deadlinePassed() || tooLong || bareLineFeed) {
            const char* reason = bareLineFeed ? " Bad Request" : tooLong ? " URI Too Long" : " Request Timeout";
            std::string body = p.toJson();
            std::string text = "HTTP/1.1 " + std::to_string(p.status) + reason +
                               "\r\nContent-Type: " + kProblemContentType + "\r\nContent-Length: " +
                               std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
            sent = writeAll(stream, text);
            line = {{"msg", "request"}, {"method", nullptr}, {"path", nullptr}, {"status", p.status},
                    {"bytes", body.size()}, {"peer", peer}};
        } else {
            return;  // the client closed the connection mid-request: nothing to answer
        }
    }
    // A client known to have left got nothing, whatever the socket took.
    const bool delivered = sent && !stream.writeFailed() && !record.clientGone;
    line["ms"] = millisecondsBetween(record.start, SteadyClock::now());
    line["sent"] = delivered;
    const LogLevel level = line.value("status", 0) >= 500 || !delivered ? LogLevel::Warning : LogLevel::Info;
    logEvent(level, std::move(line));
}

}  // namespace phongd
