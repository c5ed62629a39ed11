#include "ServeCommand.h"

#include "ExitCodes.h"

#include "HttpService.h"
#include "Log.h"
#include "RenderQueue.h"
#include "Shutdown.h"

#include <sys/resource.h>

#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

namespace phongd {

namespace {

// Each connection holds a descriptor: raise the soft limit to the hard one,
// and hold the connections to what the limit allows (with room for the
// process's own files, contexts and pipes).
void fitConnectionsToDescriptors(ServiceConfig& config) {
    constexpr int kOwnDescriptors = 128;
    rlimit limit{};
    if (getrlimit(RLIMIT_NOFILE, &limit) != 0) return;
    if (limit.rlim_cur < limit.rlim_max) {
        limit.rlim_cur = limit.rlim_max;
        setrlimit(RLIMIT_NOFILE, &limit);
        getrlimit(RLIMIT_NOFILE, &limit);
    }
    if (limit.rlim_cur == RLIM_INFINITY) return;
    const long long room = static_cast<long long>(limit.rlim_cur) - kOwnDescriptors;
    if (room < config.maxConnections) {
        logEvent(LogLevel::Warning, {{"msg", "fewer connections than asked: the descriptor limit is lower"},
                                     {"asked", config.maxConnections}, {"allowed", std::max(room, 1LL)},
                                     {"nofile", static_cast<long long>(limit.rlim_cur)}});
        config.maxConnections = static_cast<int>(std::max(room, 1LL));
    }
}

}  // namespace

int runServeCommand(ServiceConfig config, const std::vector<std::string>& unknownVariables) {
    initLogging(logLevelNamed(config.logLevel));
    for (const std::string& name : unknownVariables) {
        logEvent(LogLevel::Warning, {{"msg", "not a phongd variable; it is ignored"}, {"variable", name}});
    }
    const int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (config.workers <= 0) config.workers = cpus;
    // llvmpipe's rasterizer threads: measured with bench/WorkerLoopBench.cpp on
    // two cores (Mesa 22.3), the textbook frame with PNG encode runs at 144/s
    // with two workers × LP_NUM_THREADS=2, 123/s with one worker × 2, and only
    // 90/s with two workers × 1: the workers' contexts do not rasterize in
    // parallel on their own, as if they shared one rasterizer. So llvmpipe gets
    // every CPU, and the workers overlap encoding with drawing. A value the
    // operator set is left alone.
    const std::string llvmpipeThreads = std::to_string(cpus);
    setenv("LP_NUM_THREADS", llvmpipeThreads.c_str(), 0);

    fitConnectionsToDescriptors(config);

    // Before any thread starts: the signals go to the shutdown's thread alone.
    Shutdown shutdown;

    RenderQueue queue(config);
    const int workers = queue.waitUntilStarted();
    if (workers == 0) {
        logEvent(LogLevel::Error, {{"msg", "no render worker could start: no OpenGL context"}});
        return kExitFailure;
    }
    HttpService service(config, queue);
    const int port = service.bind();
    if (port < 0) {
        logEvent(LogLevel::Error, {{"msg", "cannot listen"}, {"host", config.host}, {"port", config.port}});
        return kExitUnavailable;
    }
    const auto info = queue.info();
    logEvent(LogLevel::Notice, {{"msg", "listening"}, {"host", config.host}, {"port", port}, {"workers", workers},
                              {"llvmpipe_threads", std::getenv("LP_NUM_THREADS")},
                              {"backend", info ? info->backend : ""}, {"gl_renderer", info ? info->renderer : ""}});

    // The first SIGTERM makes /v1/ready answer 503 at once, and stops
    // accepting --unready-ms later (on a thread of its own, so that a second
    // signal meanwhile still exits at once): run() returns, the drain begins.
    std::mutex stopMutex;
    std::condition_variable stopSignalled;
    bool stopAsked = false, runEnded = false;
    std::thread stopper([&] {
        std::unique_lock<std::mutex> lock(stopMutex);
        stopSignalled.wait(lock, [&] { return stopAsked || runEnded; });
        if (runEnded) return;
        stopSignalled.wait_for(lock, std::chrono::milliseconds(config.unreadyMs), [&] { return runEnded; });
        service.stop();
    });
    shutdown.start([&](int) {
        service.markStopping();
        std::lock_guard<std::mutex> lock(stopMutex);
        stopAsked = true;
        stopSignalled.notify_all();
    });
    const bool ok = service.run();
    {
        std::lock_guard<std::mutex> lock(stopMutex);
        runEnded = true;
        stopSignalled.notify_all();
    }
    stopper.join();
    service.drain(std::chrono::milliseconds(config.drainMs));
    logEvent(LogLevel::Notice, {{"msg", "stopped"}});
    return ok ? 0 : 1;
}

}  // namespace phongd
