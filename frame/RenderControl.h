#pragma once
// When a render must stop before it is done: at its deadline, or when whoever
// asked for it no longer wants it (the client went away, or was already
// answered 504). Renderers check it between bounded pieces of work (draw
// batches, reference tiles) and throw RenderError (Expired or Cancelled), so a
// worker outlives a request by one piece at most.
//
// Thread: the flag is set from any thread; the renderer only reads it.
#include "RenderError.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>

namespace phongd {

struct RenderControl {
    using Clock = std::chrono::steady_clock;

    std::optional<Clock::time_point> deadline;
    std::shared_ptr<const std::atomic<bool>> cancelled;  // null: nobody cancels
    // Counts the bounded pieces done (GL draw chunks, reference tiles), where
    // someone watches: tests, logs. Null: nobody counts.
    std::shared_ptr<std::atomic<long long>> chunksDone;

    RenderControl() = default;
    // From a bare deadline, as the callers that only have one pass it.
    RenderControl(std::optional<Clock::time_point> until) : deadline(until) {}  // NOLINT: implicit by design

    bool stopRequested() const {
        return (cancelled && cancelled->load(std::memory_order_relaxed)) || (deadline && Clock::now() > *deadline);
    }

    void chunkDone() const {
        if (chunksDone) chunksDone->fetch_add(1, std::memory_order_relaxed);
    }

    // Throws RenderError when the work should stop; `what` names the work for the log.
    void throwIfStopped(const char* what) const {
        if (cancelled && cancelled->load(std::memory_order_relaxed)) {
            throw RenderError(RenderError::Kind::Cancelled, std::string(what) + " was cancelled");
        }
        if (deadline && Clock::now() > *deadline) {
            throw RenderError(RenderError::Kind::Expired, std::string(what) + " passed its deadline");
        }
    }
};

}  // namespace phongd
