#pragma once
// The render workers and the bounded queue in front of them.
//
// Threads: each worker is a thread that owns one SceneRenderer (one context, its
// programs warmed at start) for its whole life; no other thread touches GL.
// submit() may be called from any thread (the HTTP threads); it never blocks:
// a full queue answers at once, so the caller can say 503.
#include "SceneComparison.h"
#include "SceneRenderer.h"
#include "ServiceConfig.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace phongd {

using SteadyClock = std::chrono::steady_clock;

enum class JobKind {
    Render,   // the scene with its method (a GL method or the reference)
    Compare,  // the scene's GL method and the reference, and their difference
};

struct RenderOutcome {
    enum class Status { Rendered, SceneError, OutOfMemory, Failed, Expired };

    Status status = Status::Failed;
    Image image;                          // Render
    std::optional<Comparison> comparison;  // Compare
    FrameTimings timings;
    std::optional<ScenePlan> plan;        // Render with a GL method: what the planner chose
    double queuedMs = 0.0;
    std::string pointer;  // SceneError: the field
    std::string detail;   // SceneError: for the client; otherwise for the log only
};

class RenderQueue {
public:
    // Starts the workers; each makes its context and warms its programs.
    RenderQueue(const ServiceConfig& config);
    ~RenderQueue();  // finishes queued work that has not expired, then joins
    RenderQueue(const RenderQueue&) = delete;
    RenderQueue& operator=(const RenderQueue&) = delete;

    // Blocks until every worker has started or failed to; returns how many run.
    int waitUntilStarted();

    // nullopt when the queue is full. A job still queued at its deadline is
    // dropped unrendered (Status::Expired).
    std::optional<std::future<RenderOutcome>> submit(Scene scene, SteadyClock::time_point deadline,
                                                     JobKind kind = JobKind::Render);

    bool ready() const;           // every worker is up and has rendered its probe frames
    int workerCount() const { return static_cast<int>(m_threads.size()); }
    std::optional<GLInfo> info() const;  // of the first worker that started

private:
    struct Job {
        Scene scene;
        JobKind kind = JobKind::Render;
        SteadyClock::time_point submitted;
        SteadyClock::time_point deadline;
        std::promise<RenderOutcome> promise;
    };

    void work(int index);
    RenderOutcome run(SceneRenderer& renderer, Job& job);

    ServiceConfig m_config;
    mutable std::mutex m_mutex;
    std::condition_variable m_jobAvailable;
    std::condition_variable m_workerStarted;
    std::deque<Job> m_jobs;
    bool m_stopping = false;
    int m_started = 0;  // workers whose renderer exists
    int m_failed = 0;   // workers that could not make one
    std::optional<GLInfo> m_info;
    std::vector<std::thread> m_threads;
};

}  // namespace phongd
