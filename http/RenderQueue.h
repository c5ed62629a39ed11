#pragma once
// The render workers, the reference pool, and the bounded queues in front of them.
//
// Threads: each GL worker is a thread that owns one SceneRenderer (one context,
// its programs warmed at start) for its whole life; no other thread touches GL.
// The reference pool is a fixed set of CPU threads, sized once at start, that
// cast the reference's rays (a "reference" render, and the reference half of a
// compare, whose short GL half runs on a GL worker first; with render.verify,
// the reference first, then the GL frames measured against it on a GL
// worker); each job casts on one thread, so N jobs never start more than N
// threads.
// submit() may be called from any thread (the HTTP threads); it never blocks:
// a full queue answers at once, so the caller can say 503.
#include "SceneComparison.h"
#include "SceneRenderer.h"
#include "ServiceConfig.h"
#include "VerifiedRender.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace phongd {

using SteadyClock = std::chrono::steady_clock;

enum class JobKind {
    Render,   // the scene with its method (a GL method or the reference)
    Compare,  // the scene's GL method and the reference, and their difference
};

struct RenderOutcome {
    enum class Status { Rendered, SceneError, OutOfMemory, Failed, Expired, Cancelled };

    Status status = Status::Failed;
    Image image;                          // Render
    std::optional<Comparison> comparison;  // Compare
    FrameTimings timings;
    std::optional<ScenePlan> plan;        // Render with a GL method: what the planner chose
    std::string verifiedHeader;           // Render with render.verify: Phongd-Verified-Error
    std::optional<VerifiedFrame> verified;  // Compare with render.verify: the loop (its image in comparison)
    double maxError = 0.0;                // with render.verify: the budget it was measured against
    double queuedMs = 0.0;
    std::string pointer;  // SceneError: the field
    std::string detail;   // SceneError: for the client; otherwise for the log only
};

// A submitted job: its outcome to come, and the flag that cancels it.
struct RenderTicket {
    std::future<RenderOutcome> outcome;
    std::shared_ptr<std::atomic<bool>> cancelled;
};

// Whether the queue can take work now, and if not, why (for /v1/ready).
struct QueueReadiness {
    bool ready = false;
    // Every worker of a kind is stuck far past its deadline: only a restart helps.
    bool wedged = false;
    std::string reason;   // empty when ready
};

class RenderQueue {
public:
    // Starts the GL workers (each makes its context and warms its programs) and
    // the reference pool.
    RenderQueue(const ServiceConfig& config);
    ~RenderQueue();  // finishes queued work that is not cancelled or expired, then joins
    RenderQueue(const RenderQueue&) = delete;
    RenderQueue& operator=(const RenderQueue&) = delete;

    // Blocks until every worker has started or failed to; returns how many run.
    int waitUntilStarted();

    // nullopt when the queue is full. A job still queued at its deadline is
    // dropped unrendered (Status::Expired).
    std::optional<RenderTicket> submit(Scene scene, SteadyClock::time_point deadline,
                                       JobKind kind = JobKind::Render);

    // Nobody waits for the job any more: a queued job leaves its queue at once
    // (its slot is free for the next), a running one stops at the renderer's
    // next check. pastDeadline: it was answered 504 (counts towards readiness).
    void cancel(const RenderTicket& ticket, bool pastDeadline);
    // Cancels every job, queued or running (the end of a shutdown's drain).
    void cancelAll();

    bool ready() const { return readiness().ready; }
    QueueReadiness readiness() const;
    int workerCount() const { return static_cast<int>(m_glThreads.size()); }
    int referenceThreadCount() const { return static_cast<int>(m_cpuThreads.size()); }
    std::optional<GLInfo> info() const;  // of the first worker that started
    // For /metrics: jobs waiting for a worker (GL and reference queues), and
    // workers (GL and reference pool) running a job now.
    int queuedJobs() const;
    int busyWorkers() const;

private:
    struct Job {
        Scene scene;
        JobKind kind = JobKind::Render;
        SteadyClock::time_point submitted;
        SteadyClock::time_point deadline;
        std::shared_ptr<std::atomic<bool>> cancelled;
        std::promise<RenderOutcome> promise;
        std::optional<Comparison> comparison;  // Compare: the GL half, done
        std::shared_ptr<const ReferenceFrame> reference;  // render.verify: the reference, cast, for the GL frames
        double earlierQueuedMs = 0.0;          // Compare: its wait for a GL worker
    };
    // What a worker runs now, for readiness and for cancelAll().
    struct Running {
        SteadyClock::time_point deadline;
        std::shared_ptr<std::atomic<bool>> cancelled;
    };

    void glWork(int index);
    void cpuWork(int index);
    // Takes the next job that is not cancelled from jobs; false when stopping and empty.
    bool take(std::deque<Job>& jobs, std::condition_variable& available, const bool& stopping, Job& job,
              int busyIndex);
    // The outcome of a job that stops here (rendered, failed, expired, cancelled).
    void finish(Job& job, RenderOutcome outcome, int busyIndex);
    // Runs body unless the job is past its deadline; what it throws becomes the outcome.
    RenderOutcome attempt(Job& job, const std::function<void(RenderOutcome&, const RenderControl&)>& body);
    RenderOutcome runGL(SceneRenderer& renderer, Job& job, bool& handedOn);
    RenderOutcome runReference(Job& job, bool& handedOn);
    // Moves a job on to the other queue (m_mutex not held): its wait so far counts as queued.
    void handOn(Job& job, double queuedMs, std::deque<Job>& to, std::condition_variable& available);
    static RenderOutcome outcomeOf(const std::exception_ptr& error);
    void noteDeadlineMiss();  // m_mutex held

    ServiceConfig m_config;
    mutable std::mutex m_mutex;
    std::condition_variable m_glAvailable;
    std::condition_variable m_cpuAvailable;
    std::condition_variable m_workerStarted;
    std::deque<Job> m_glJobs;
    std::deque<Job> m_cpuJobs;
    bool m_stopping = false;     // no new work; GL workers leave once their queue is empty
    bool m_cpuStopping = false;  // the same for the reference pool, once no GL worker can hand it a compare
    int m_started = 0;  // GL workers whose renderer exists
    int m_failed = 0;   // GL workers that could not make one
    std::optional<GLInfo> m_info;
    std::vector<std::optional<Running>> m_running;  // per worker: GL workers first, then the reference pool
    int m_missStreak = 0;  // jobs in a row that ended past their deadline
    SteadyClock::time_point m_lastMiss;
    std::vector<std::thread> m_glThreads;
    std::vector<std::thread> m_cpuThreads;
};

}  // namespace phongd
