#pragma once
// One request on its connection's thread, from its first byte to the end of
// its answer's last write. The connection's thread reads the request, runs its
// handler and writes its answer, so the record can travel in a thread-local.
// httplib calls its logger before it writes the answer: the logger only keeps
// the line here, and the connection's loop writes it once the answer is sent,
// with the whole time and whether the answer reached the socket.
#include "ConnectionStream.h"
#include "Metrics.h"
#include "RenderQueue.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstddef>
#include <optional>

namespace phongd {

struct RequestRecord {
    SteadyClock::time_point start;  // the first byte (a new connection: its accept)
    ConnectionStream* stream = nullptr;
    std::optional<nlohmann::json> line;  // the log line, kept by the logger
    bool closes = false;       // the answer says Connection: close
    bool clientGone = false;   // the client went away before its answer
    std::size_t bodyBytes = 0;  // reserved from the bodies' budget until the request ends
    const char* rejection = RejectReason::kOther;  // why, where the answer is a 503
    bool cacheHit = false;                         // answered from the image cache
};

// The request its connection's thread is serving; nullptr between requests.
inline thread_local RequestRecord* t_request = nullptr;

// When the request began: its record's start, or now outside one.
inline SteadyClock::time_point requestStart() { return t_request ? t_request->start : SteadyClock::now(); }

// How long a connection closed with its client still sending reads on before
// it closes (ConnectionStream::discardUntilClosed): long enough for a body on
// loopback or a fast network to end, short enough not to hold the slot.
constexpr std::chrono::milliseconds kDiscardBeforeClose{2000};

}  // namespace phongd
