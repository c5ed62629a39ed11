#pragma once
// How `phongd serve` takes its signals (docs/operations.md):
// - SIGTERM or SIGINT: the first begins the shutdown (onStop runs once, on
//   the signal thread); a second, while it drains, exits at once.
// - SIGHUP: logged and otherwise ignored (phongd has nothing to reload); it
//   must not end the process and drop the requests in flight.
//
// Thread: construct it on the main thread before any other thread starts, so
// that every thread inherits the mask and only the signal thread takes them.
#include <atomic>
#include <functional>
#include <signal.h>
#include <thread>

namespace phongd {

class Shutdown {
public:
    Shutdown();   // blocks the signals in this thread and all it starts later
    ~Shutdown();  // ends the signal thread
    Shutdown(const Shutdown&) = delete;
    Shutdown& operator=(const Shutdown&) = delete;

    // Starts the signal thread.
    void start(std::function<void(int signal)> onStop);

private:
    void wait();

    sigset_t m_signals;
    std::function<void(int)> m_onStop;
    std::atomic<bool> m_finished{false};
    std::thread m_thread;
};

}  // namespace phongd
