#include "RenderQueue.h"

#include "Log.h"
#include "Milliseconds.h"
#include "RenderError.h"

namespace phongd {

RenderQueue::RenderQueue(const ServiceConfig& config) : m_config(config) {
    const int workers = std::max(config.workers, 1);
    m_threads.reserve(static_cast<std::size_t>(workers));
    for (int i = 0; i < workers; ++i) m_threads.emplace_back([this, i] { work(i); });
}

RenderQueue::~RenderQueue() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stopping = true;
    }
    m_jobAvailable.notify_all();
    for (std::thread& thread : m_threads) thread.join();
    // Jobs no worker could take (every worker failed to start) are answered too.
    for (Job& job : m_jobs) {
        RenderOutcome outcome;
        outcome.status = RenderOutcome::Status::Failed;
        outcome.detail = "the service is stopping";
        job.promise.set_value(std::move(outcome));
    }
}

int RenderQueue::waitUntilStarted() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_workerStarted.wait(lock, [this] { return m_started + m_failed == workerCount(); });
    return m_started;
}

bool RenderQueue::ready() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_started == workerCount();
}

std::optional<GLInfo> RenderQueue::info() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_info;
}

std::optional<std::future<RenderOutcome>> RenderQueue::submit(Scene scene, SteadyClock::time_point deadline,
                                                              JobKind kind) {
    std::future<RenderOutcome> future;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_stopping || m_started == 0 || m_jobs.size() >= static_cast<std::size_t>(m_config.queueCapacity)) {
            return std::nullopt;
        }
        m_jobs.push_back(Job{std::move(scene), kind, SteadyClock::now(), deadline, {}});
        future = m_jobs.back().promise.get_future();
    }
    m_jobAvailable.notify_one();
    return future;
}

void RenderQueue::work(int index) {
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

    for (;;) {
        Job job;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_jobAvailable.wait(lock, [this] { return m_stopping || !m_jobs.empty(); });
            if (m_jobs.empty()) break;  // stopping, and nothing left
            job = std::move(m_jobs.front());
            m_jobs.pop_front();
        }
        job.promise.set_value(run(*renderer, job));
    }
}

RenderOutcome RenderQueue::run(SceneRenderer& renderer, Job& job) {
    RenderOutcome outcome;
    const SteadyClock::time_point start = SteadyClock::now();
    outcome.queuedMs = millisecondsBetween(job.submitted, start);
    if (start >= job.deadline) {
        outcome.status = RenderOutcome::Status::Expired;
        return outcome;
    }
    const RenderControl control(job.deadline);
    try {
        if (job.kind == JobKind::Compare) {
            outcome.comparison = compareWithReference(renderer.gl(), job.scene, control);
        } else {
            outcome.image = renderer.render(job.scene, Readback::ForOutput, &outcome.timings, control);
            if (job.scene.render.shading != ShadingMethod::Reference) outcome.plan = renderer.gl().lastPlan();
        }
        outcome.status = RenderOutcome::Status::Rendered;
    } catch (const RenderError& error) {
        outcome.detail = error.what();
        switch (error.kind()) {
        case RenderError::Kind::Scene:
            outcome.status = RenderOutcome::Status::SceneError;
            outcome.pointer = error.pointer();
            break;
        case RenderError::Kind::OutOfMemory: outcome.status = RenderOutcome::Status::OutOfMemory; break;
        case RenderError::Kind::Expired:
        case RenderError::Kind::Cancelled: outcome.status = RenderOutcome::Status::Expired; break;
        case RenderError::Kind::Internal: outcome.status = RenderOutcome::Status::Failed; break;
        }
    } catch (const std::exception& error) {
        outcome.status = RenderOutcome::Status::Failed;
        outcome.detail = error.what();
    }
    return outcome;
}

}  // namespace phongd
