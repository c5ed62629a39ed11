#include "HelperThreads.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace phongd {

namespace {

constexpr std::size_t kParallelBytes = 256 * 1024;
constexpr unsigned kMaxHelpers = 3;

// The cores this process may run on (a container's cpuset, taskset), else
// the machine's.
unsigned allowedCores() {
    cpu_set_t allowed;
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0) {
        return static_cast<unsigned>(CPU_COUNT(&allowed));
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

// A helper is sent to a core other than the caller's. Left to the scheduler, a
// thread started while the other core sleeps waits on the caller's own core
// until the caller's time slice ends or a balancing pass moves it: 1 to 3 ms
// on a 2-core virtual machine after 20 ms idle (the caller busy meanwhile), so
// that a 2 ms read had no help at all; sent to the other core, it starts in
// about 0.23 ms (the time to wake that core). Where no other core is allowed,
// it stays where it is.
void sendToAnotherCore(std::thread& helper) {
    cpu_set_t others;
    if (sched_getaffinity(0, sizeof others, &others) != 0) return;
    const int current = sched_getcpu();
    if (current >= 0 && current < CPU_SETSIZE) CPU_CLR(current, &others);
    if (CPU_COUNT(&others) > 0) pthread_setaffinity_np(helper.native_handle(), sizeof others, &others);
}

// The cores no thread is waiting for now: the cores less the threads the
// kernel has runnable (/proc/loadavg's fourth field, the caller included).
// None where it cannot be read.
unsigned idleCores() {
    std::FILE* file = std::fopen("/proc/loadavg", "r");
    if (!file) return 0;
    double averages[3];
    unsigned runnable = 0, threads = 0;
    const int read = std::fscanf(file, "%lf %lf %lf %u/%u", &averages[0], &averages[1], &averages[2], &runnable, &threads);
    std::fclose(file);
    const unsigned cores = allowedCores();
    return read == 5 && runnable < cores ? cores - runnable : 0;
}

}  // namespace

unsigned helpersFor(std::size_t bytes, std::size_t items) {
    if (bytes < kParallelBytes || items < 2) return 0;
    return static_cast<unsigned>(std::min<std::size_t>({allowedCores() - 1, kMaxHelpers, items - 1}));
}

namespace {

// How often shareWorkOnIdleCores looks for idle cores: before each of the
// caller's first this many pieces (each a look at /proc/loadavg, some
// microseconds; a piece of an inline mesh is some hundred).
constexpr int kIdleLooks = 4;

void shareWork(std::size_t count, unsigned helpers, bool onIdleCores, const std::function<void(std::size_t)>& work) {
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> failures(helpers + 1);
    // One thread's share: the next piece not taken yet, till none is left,
    // each after beforeEach() (the caller's looks for idle cores).
    auto share = [&](std::exception_ptr& failure, const auto& beforeEach) {
        try {
            for (std::size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) {
                beforeEach();
                work(k);
            }
        } catch (...) {
            failure = std::current_exception();
            next = count;  // the others take no more
        }
    };
    std::vector<std::thread> threads;
    threads.reserve(helpers);
    auto start = [&](unsigned more) {
        for (unsigned h = 0; h < more && threads.size() < helpers; ++h) {
            try {
                std::exception_ptr& failure = failures[threads.size() + 1];
                threads.emplace_back([&share, &failure] { share(failure, [] {}); });
                sendToAnotherCore(threads.back());
            } catch (const std::system_error&) {
                return;  // no thread to be had: the others do its share
            }
        }
    };
    // On idle cores, the caller looks before each of its first pieces; each
    // helper started there is runnable from then on, so the next look counts
    // it and starts no more than the cores left idle.
    int looks = 0;
    auto lookForIdleCores = [&] {
        if (!onIdleCores || looks >= kIdleLooks || threads.size() >= helpers) return;
        ++looks;
        start(idleCores());
    };
    if (!onIdleCores) start(helpers);
    share(failures[0], lookForIdleCores);
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& failure : failures) {
        if (failure) std::rethrow_exception(failure);
    }
}

}  // namespace

void shareWork(std::size_t count, unsigned helpers, const std::function<void(std::size_t)>& work) {
    shareWork(count, helpers, false, work);
}

void shareWorkOnIdleCores(std::size_t count, unsigned helpers, const std::function<void(std::size_t)>& work) {
    shareWork(count, helpers, true, work);
}

}  // namespace phongd
