#pragma once
// W3C Trace Context (https://www.w3.org/TR/trace-context/): a client's
// `traceparent` header, so that a request's log line can be found from the
// trace it belongs to. phongd takes part as one span: it keeps the caller's
// trace id, makes a span id of its own, and answers with its own traceparent.
//
// Thread: any.
#include <optional>
#include <string>

namespace phongd {

struct TraceParent {
    std::string traceId;   // 32 lower-case hex digits, not all zero
    std::string parentId;  // the caller's span: 16 lower-case hex digits, not all zero
    std::string flags;     // 2 hex digits ("01": sampled)
};

// The header's value parsed, or nullopt when it is not a valid traceparent
// (then, as the recommendation says, the request starts no trace of ours).
std::optional<TraceParent> parseTraceParent(const std::string& value);

// A fresh span id: 16 hex digits, never all zero.
std::string newSpanId();

// "00-TRACE-SPAN-FLAGS": the traceparent phongd answers with.
std::string traceParentHeader(const TraceParent& caller, const std::string& spanId);

}  // namespace phongd
