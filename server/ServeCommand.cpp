#include "ServeCommand.h"

#include "HttpService.h"
#include "Log.h"
#include "RenderQueue.h"

#include <csignal>
#include <cstdlib>
#include <pthread.h>
#include <string>
#include <thread>

namespace phongd {

int runServeCommand(ServiceConfig config) {
    initLogging();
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

    // SIGINT and SIGTERM are taken by one thread with sigwait, blocked in all
    // others (the mask is inherited by every thread started after this).
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    RenderQueue queue(config);
    const int workers = queue.waitUntilStarted();
    if (workers == 0) {
        logEvent(LogLevel::Error, {{"msg", "no render worker could start: no OpenGL context"}});
        return 1;
    }
    HttpService service(config, queue);
    const int port = service.bind();
    if (port < 0) {
        logEvent(LogLevel::Error, {{"msg", "cannot listen"}, {"host", config.host}, {"port", config.port}});
        return 1;
    }
    const auto info = queue.info();
    logEvent(LogLevel::Info, {{"msg", "listening"}, {"host", config.host}, {"port", port}, {"workers", workers},
                              {"llvmpipe_threads", std::getenv("LP_NUM_THREADS")},
                              {"backend", info ? info->backend : ""}, {"gl_renderer", info ? info->renderer : ""}});

    std::thread signalWaiter([&] {
        int received = 0;
        sigwait(&signals, &received);
        logEvent(LogLevel::Info, {{"msg", "stopping"}, {"signal", received}});
        service.stop();
    });
    const bool ok = service.run();
    if (!ok) {
        // The listener ended by itself: wake the signal thread so it can be joined.
        pthread_kill(signalWaiter.native_handle(), SIGTERM);
    }
    signalWaiter.join();
    logEvent(LogLevel::Info, {{"msg", "stopped"}});
    return ok ? 0 : 1;
}

}  // namespace phongd
