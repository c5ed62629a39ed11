#include "RenderQueue.h"

#include "Log.h"
#include "Milliseconds.h"
#include "RenderError.h"

#include <algorithm>

namespace phongd {

namespace {

// A job still running this long past its deadline is stuck (renderers check
// their deadline between bounded pieces of work, so it is one the checks do
// not reach): /v1/ready says to send no work here.
constexpr auto kStuckAfter = std::chrono::seconds(5);
// Liveness fails only when every worker of a kind (every GL worker, or every
// reference thread) has been stuck this long: a frame that is only slow, or
// one stuck worker beside others that serve, is no reason for a restart that
// would take every other request on the instance with it.
constexpr auto kWedgedAfter = std::chrono::seconds(60);
// How long after the last of a run of deadline misses /v1/ready stays 503.
constexpr auto kMissWindowAtLeast = std::chrono::seconds(5);

// render.verify on a GL method: the reference first, the frames after (VerifiedRender.h).
bool verifying(const Scene& scene) {
    return scene.render.verify && scene.render.shading != ShadingMethod::Reference;
}

}  // namespace

RenderQueue::RenderQueue(const ServiceConfig& config) : m_config(config) {
    const int workers = std::max(config.workers, 1);
    const int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int referenceThreads = config.referenceThreads > 0 ? config.referenceThreads : cpus;
    m_running.resize(static_cast<std::size_t>(workers + referenceThreads));
    m_glThreads.reserve(static_cast<std::size_t>(workers));
    for (int i = 0; i < workers; ++i) m_glThreads.emplace_back([this, i] { glWork(i); });
    m_cpuThreads.reserve(static_cast<std::size_t>(referenceThreads));
    for (int i = 0; i < referenceThreads; ++i) m_cpuThreads.emplace_back([this, i, workers] { cpuWork(workers + i); });
}

RenderQueue::~RenderQueue() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stopping = true;
    }
    m_glAvailable.notify_all();
    m_cpuAvailable.notify_all();
    for (std::thread& thread : m_glThreads) thread.join();
    // GL workers are gone: no compare moves to the reference pool any more.
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_cpuStopping = true;
    }
    m_cpuAvailable.notify_all();
    for (std::thread& thread : m_cpuThreads) thread.join();
    // Jobs no worker could take (every worker failed to start) are answered too.
    for (std::deque<Job>* jobs : {&m_glJobs, &m_cpuJobs}) {
        for (Job& job : *jobs) {
            RenderOutcome outcome;
            outcome.status = RenderOutcome::Status::Failed;
            outcome.detail = "the service is stopping";
            job.promise.set_value(std::move(outcome));
        }
    }
}

int RenderQueue::waitUntilStarted() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_workerStarted.wait(lock, [this] { return m_started + m_failed == workerCount(); });
    return m_started;
}

int RenderQueue::queuedJobs() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return static_cast<int>(m_glJobs.size() + m_cpuJobs.size());
}

int RenderQueue::busyWorkers() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return static_cast<int>(std::count_if(m_running.begin(), m_running.end(), [](const auto& r) { return r.has_value(); }));
}

QueueReadiness RenderQueue::readiness() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto now = SteadyClock::now();
    QueueReadiness r;
    const std::size_t glWorkers = m_glThreads.size();
    std::size_t wedgedGl = 0, wedgedCpu = 0;
    std::optional<SteadyClock::duration> longestPast;
    for (std::size_t i = 0; i < m_running.size(); ++i) {
        const auto& running = m_running[i];
        if (!running || now <= running->deadline + kStuckAfter) continue;
        longestPast = std::max(longestPast.value_or(SteadyClock::duration::zero()), now - running->deadline);
        if (now > running->deadline + kWedgedAfter) ++(i < glWorkers ? wedgedGl : wedgedCpu);
    }
    if (longestPast) {
        r.wedged = (glWorkers > 0 && wedgedGl == glWorkers) || (m_running.size() > glWorkers && wedgedCpu == m_running.size() - glWorkers);
        r.reason = "a render has run " +
                   std::to_string(std::chrono::duration_cast<std::chrono::seconds>(*longestPast).count()) +
                   " s past its deadline";
        if (r.wedged) r.reason = "every worker of a kind is stuck: " + r.reason;
        return r;
    }
    if (m_started < workerCount()) {
        r.reason = "the render workers are still starting";
        return r;
    }
    const auto capacity = static_cast<std::size_t>(m_config.queueCapacity);
    if (m_glJobs.size() >= capacity || m_cpuJobs.size() >= capacity) {
        r.reason = "the queue is full";
        return r;
    }
    const int threshold = std::max(3, workerCount());
    const auto window = std::max<SteadyClock::duration>(kMissWindowAtLeast,
                                                        std::chrono::milliseconds(m_config.renderDeadlineMs));
    if (m_missStreak >= threshold && now - m_lastMiss < window) {
        r.reason = "the last " + std::to_string(m_missStreak) + " renders passed their deadline";
        return r;
    }
    r.ready = true;
    return r;
}

std::optional<GLInfo> RenderQueue::info() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_info;
}

std::optional<RenderTicket> RenderQueue::submit(Scene scene, SteadyClock::time_point deadline, JobKind kind) {
    RenderTicket ticket;
    ticket.cancelled = std::make_shared<std::atomic<bool>>(false);
    // A reference render needs no GL: straight to the reference pool. A
    // verified one (render or compare) casts its reference there first, and
    // draws its GL frames against it afterwards.
    const bool reference = scene.render.shading == ShadingMethod::Reference;
    const bool onCpu = (kind == JobKind::Render && reference) || verifying(scene);
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        std::deque<Job>& jobs = onCpu ? m_cpuJobs : m_glJobs;
        if (m_stopping || m_started == 0 || jobs.size() >= static_cast<std::size_t>(m_config.queueCapacity)) {
            return std::nullopt;
        }
        jobs.push_back(Job{std::move(scene), kind, SteadyClock::now(), deadline, ticket.cancelled, {}, {}, {}, 0.0});
        ticket.outcome = jobs.back().promise.get_future();
    }
    (onCpu ? m_cpuAvailable : m_glAvailable).notify_one();
    return ticket;
}

void RenderQueue::cancel(const RenderTicket& ticket, bool pastDeadline) {
    if (!ticket.cancelled) return;
    ticket.cancelled->store(true);
    std::lock_guard<std::mutex> lock(m_mutex);
    if (pastDeadline) noteDeadlineMiss();
    // A job still queued leaves now; its promise goes with it (nobody waits).
    for (std::deque<Job>* jobs : {&m_glJobs, &m_cpuJobs}) {
        jobs->erase(std::remove_if(jobs->begin(), jobs->end(),
                                   [&](const Job& job) { return job.cancelled == ticket.cancelled; }),
                    jobs->end());
    }
}

void RenderQueue::cancelAll() {
    std::lock_guard<std::mutex> lock(m_mutex);
    for (auto& running : m_running) {
        if (running) running->cancelled->store(true);
    }
    for (std::deque<Job>* jobs : {&m_glJobs, &m_cpuJobs}) {
        for (Job& job : *jobs) job.cancelled->store(true);
        jobs->clear();
    }
    m_stopping = true;
}

void RenderQueue::noteDeadlineMiss() {
    ++m_missStreak;
    m_lastMiss = SteadyClock::now();
}

bool RenderQueue::take(std::deque<Job>& jobs, std::condition_variable& available, const bool& stopping, Job& job,
                       int busyIndex) {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_running[static_cast<std::size_t>(busyIndex)].reset();
    for (;;) {
        available.wait(lock, [&] { return stopping || !jobs.empty(); });
        if (jobs.empty()) return false;  // stopping, and nothing left
        job = std::move(jobs.front());
        jobs.pop_front();
        if (job.cancelled->load()) continue;  // answered already: nobody waits
        m_running[static_cast<std::size_t>(busyIndex)] = Running{job.deadline, job.cancelled};
        return true;
    }
}

void RenderQueue::finish(Job& job, RenderOutcome outcome, int busyIndex) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_running[static_cast<std::size_t>(busyIndex)].reset();
        if (outcome.status == RenderOutcome::Status::Expired) noteDeadlineMiss();
        if (outcome.status == RenderOutcome::Status::Rendered || outcome.status == RenderOutcome::Status::SceneError) {
            m_missStreak = 0;
        }
    }
    job.promise.set_value(std::move(outcome));
}

void RenderQueue::glWork(int index) {
    std::unique_ptr<SceneRenderer> renderer;
    try {
        renderer = std::make_unique<SceneRenderer>(m_config.context, m_config.limits);
    } catch (const std::exception& error) {
        logEvent(LogLevel::Error, {{"msg", "render worker failed to start"}, {"worker", index}, {"error", error.what()}});
        std::lock_guard<std::mutex> lock(m_mutex);
        ++m_failed;
        m_workerStarted.notify_all();
        return;
    }
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        ++m_started;
        if (!m_info) m_info = renderer->info();
    }
    m_workerStarted.notify_all();

    Job job;
    while (take(m_glJobs, m_glAvailable, m_stopping, job, index)) {
        bool handedOn = false;
        RenderOutcome outcome = runGL(*renderer, job, handedOn);
        if (!handedOn) finish(job, std::move(outcome), index);
    }
}

void RenderQueue::cpuWork(int index) {
    Job job;
    while (take(m_cpuJobs, m_cpuAvailable, m_cpuStopping, job, index)) {
        bool handedOn = false;
        RenderOutcome outcome = runReference(job, handedOn);
        if (!handedOn) finish(job, std::move(outcome), index);
    }
}

void RenderQueue::handOn(Job& job, double queuedMs, std::deque<Job>& to, std::condition_variable& available) {
    job.earlierQueuedMs = queuedMs;
    job.submitted = SteadyClock::now();
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        to.push_back(std::move(job));
    }
    available.notify_one();
}

RenderOutcome RenderQueue::outcomeOf(const std::exception_ptr& error) {
    RenderOutcome outcome;
    try {
        std::rethrow_exception(error);
    } catch (const RenderError& e) {
        outcome.detail = e.what();
        switch (e.kind()) {
        case RenderError::Kind::Scene:
            outcome.status = RenderOutcome::Status::SceneError;
            outcome.pointer = e.pointer();
            break;
        case RenderError::Kind::OutOfMemory: outcome.status = RenderOutcome::Status::OutOfMemory; break;
        case RenderError::Kind::Expired: outcome.status = RenderOutcome::Status::Expired; break;
        case RenderError::Kind::Cancelled: outcome.status = RenderOutcome::Status::Cancelled; break;
        case RenderError::Kind::Internal: outcome.status = RenderOutcome::Status::Failed; break;
        }
    } catch (const std::exception& e) {
        outcome.status = RenderOutcome::Status::Failed;
        outcome.detail = e.what();
    } catch (...) {
        outcome.status = RenderOutcome::Status::Failed;
        outcome.detail = "unknown error";
    }
    return outcome;
}

RenderOutcome RenderQueue::attempt(Job& job, const std::function<void(RenderOutcome&, const RenderControl&)>& body) {
    RenderOutcome outcome;
    const SteadyClock::time_point start = SteadyClock::now();
    // A compare's queue time is both waits: for a GL worker, then for a reference thread.
    outcome.queuedMs = job.earlierQueuedMs + millisecondsBetween(job.submitted, start);
    if (start >= job.deadline) {
        outcome.status = RenderOutcome::Status::Expired;
        return outcome;
    }
    RenderControl control(job.deadline);
    control.cancelled = job.cancelled;
    try {
        body(outcome, control);
    } catch (...) {
        RenderOutcome failed = outcomeOf(std::current_exception());
        failed.queuedMs = outcome.queuedMs;
        return failed;
    }
    return outcome;
}

RenderOutcome RenderQueue::runGL(SceneRenderer& renderer, Job& job, bool& handedOn) {
    return attempt(job, [&](RenderOutcome& outcome, const RenderControl& control) {
        if (job.reference) {
            // render.verify, its reference cast: the loop's GL frames, measured against it.
            VerifiedComparison verified = compareVerified(renderer.gl(), job.scene, m_config.limits, *job.reference, control);
            outcome.maxError = job.scene.render.maxError;
            if (job.kind == JobKind::Compare) {
                outcome.comparison = std::move(verified.comparison);
                outcome.verified = std::move(verified.frame);
            } else {
                outcome.image = std::move(verified.comparison.methodImage);
                outcome.plan = verified.frame.plan;
                outcome.verifiedHeader = verifiedHeader(verified.frame, outcome.maxError);
                outcome.timings = FrameTimings{verified.frame.glMs + verified.frame.referenceMs, 0.0};
            }
            outcome.status = RenderOutcome::Status::Rendered;
            return;
        }
        if (job.kind == JobKind::Compare) {
            // The GL half here; the rays on the reference pool, whatever its queue holds.
            job.comparison = renderMethodForComparison(renderer.gl(), job.scene, control);
            handOn(job, outcome.queuedMs, m_cpuJobs, m_cpuAvailable);
            handedOn = true;
            return;
        }
        outcome.image = renderer.render(job.scene, Readback::ForOutput, &outcome.timings, control);
        outcome.plan = renderer.gl().lastPlan();
        outcome.verifiedHeader = renderer.lastVerifiedHeader();
        outcome.status = RenderOutcome::Status::Rendered;
    });
}

RenderOutcome RenderQueue::runReference(Job& job, bool& handedOn) {
    return attempt(job, [&](RenderOutcome& outcome, const RenderControl& control) {
        if (verifying(job.scene)) {
            // The reference on this one thread, admitted with the first GL frame's
            // cost beside it; then to a GL worker for the frames (runGL).
            job.reference = std::make_shared<const ReferenceFrame>(
                renderVerifyingReference(job.scene, m_config.limits, 1, control));
            handOn(job, outcome.queuedMs, m_glJobs, m_glAvailable);
            handedOn = true;
            return;
        }
        if (job.comparison) {
            completeComparison(*job.comparison, job.scene, 1, control);
            outcome.comparison = std::move(job.comparison);
        } else {
            // Priced with the service's limits, as every frame it draws.
            const CostEstimate cost = estimateCost(job.scene, m_config.limits, 1);
            ReferenceFrame frame = renderReference(job.scene, 0, 1, control, referenceWork(cost));
            outcome.timings = FrameTimings{frame.renderMs, 0.0, 0};
            outcome.image = std::move(frame.image);
        }
        outcome.status = RenderOutcome::Status::Rendered;
    });
}

}  // namespace phongd
