#include "Shutdown.h"

#include "Log.h"

#include <pthread.h>
#include <unistd.h>

namespace phongd {

Shutdown::Shutdown() {
    sigemptyset(&m_signals);
    sigaddset(&m_signals, SIGINT);
    sigaddset(&m_signals, SIGTERM);
    sigaddset(&m_signals, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &m_signals, nullptr);
}

Shutdown::~Shutdown() {
    if (!m_thread.joinable()) return;
    m_finished = true;
    pthread_kill(m_thread.native_handle(), SIGHUP);  // wakes sigwait; the flag says it is over
    m_thread.join();
}

void Shutdown::start(std::function<void(int)> onStop) {
    m_onStop = std::move(onStop);
    m_thread = std::thread([this] { wait(); });
}

void Shutdown::wait() {
    bool stopping = false;
    for (;;) {
        int received = 0;
        if (sigwait(&m_signals, &received) != 0) continue;
        if (m_finished) return;
        if (received == SIGHUP) {
            logEvent(LogLevel::Info, {{"msg", "SIGHUP: nothing to reload, serving on"}, {"signal", received}});
            continue;
        }
        if (stopping) {
            logEvent(LogLevel::Warning, {{"msg", "second stop signal: exiting now"}, {"signal", received}});
            _exit(128 + received);
        }
        stopping = true;
        logEvent(LogLevel::Info, {{"msg", "stopping"}, {"signal", received}});
        m_onStop(received);
    }
}

}  // namespace phongd
