#include "HelperThreads.h"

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
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    return read == 5 && runnable < cores ? cores - runnable : 0;
}

}  // namespace

unsigned helpersFor(std::size_t bytes, std::size_t items) {
    if (bytes < kParallelBytes || items < 2) return 0;
    // A helper waiting for a core would make the caller wait at the join:
    // on a busy machine the caller does it all, as it did alone.
    return static_cast<unsigned>(std::min<std::size_t>({idleCores(), kMaxHelpers, items - 1}));
}

void shareWork(std::size_t count, unsigned helpers, const std::function<void(std::size_t)>& work) {
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> failures(helpers + 1);
    auto share = [&](std::exception_ptr& failure) {
        try {
            for (std::size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) work(k);
        } catch (...) {
            failure = std::current_exception();
            next = count;  // the others take no more
        }
    };
    std::vector<std::thread> threads;
    threads.reserve(helpers);
    for (unsigned h = 0; h < helpers; ++h) {
        try {
            threads.emplace_back(share, std::ref(failures[h + 1]));
        } catch (const std::system_error&) {
            break;  // no thread to be had: the others do its share
        }
    }
    share(failures[0]);
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& failure : failures) {
        if (failure) std::rethrow_exception(failure);
    }
}

}  // namespace phongd
