#include "FrameMemory.h"

#include <malloc.h>
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <thread>

namespace phongd {

namespace {

// How often the watcher looks, and how much free heap is worth a trim.
constexpr auto kWatchPeriod = std::chrono::milliseconds(500);
constexpr std::size_t kTrimWorthBytes = std::size_t(16) << 20;

void watchFreedMemory() {
    // A helper thread takes no process signal: started before a server sets
    // up its signal handling, it would otherwise be where SIGTERM lands, and
    // die of it with the whole process instead of draining.
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, nullptr);
    std::size_t lastInUse = 0;
    bool trimmedSinceActivity = false;
    int looksSinceHoardTrim = 0;
    for (;;) {
        std::this_thread::sleep_for(kWatchPeriod);
        const struct mallinfo2 info = mallinfo2();
        // Idle: nothing allocated or freed since the last look (in use is
        // unchanged to the byte). A trim leaves the free chunks counted as
        // free (their pages are given back, not the chunks), so it is done
        // once an idle spell. Under load, only a hoard past the cap is
        // returned, at most every few seconds, so frames keep a warm heap.
        const bool idle = info.uordblks == lastInUse;
        if (!idle) trimmedSinceActivity = false;
        lastInUse = info.uordblks;
        ++looksSinceHoardTrim;
        if (idle && !trimmedSinceActivity && info.fordblks > kTrimWorthBytes) {
            malloc_trim(0);
            trimmedSinceActivity = true;
        } else if (info.fordblks > kMaxRetainedBytes && looksSinceHoardTrim >= 10) {
            malloc_trim(0);
            looksSinceHoardTrim = 0;
        }
    }
}

}  // namespace

void retainFreedFrameMemory() {
    // 32 MiB is glibc's largest mmap threshold on 64-bit: anything smaller
    // comes from the heap. The trim threshold keeps up to 64 MiB of freed
    // heap top instead of returning it after each frame; the watcher returns
    // the rest, from every arena, once idle.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
    static const bool started = [] {
        std::thread(watchFreedMemory).detach();
        return true;
    }();
    (void)started;
}

std::size_t retainedFreeBytes() { return mallinfo2().fordblks; }

}  // namespace phongd
