// Freed heap memory goes back to the kernel once the process is idle: the
// allocator policy keeps a warm heap for frames, not the peak of a burst.
#include "FrameMemory.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace phongd {
namespace {

long residentKiB() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kGlibcAllocator = false;  // ASan's allocator: no mallinfo2, no malloc_trim
#else
constexpr bool kGlibcAllocator = true;
#endif

TEST(FrameMemoryTest, ABurstOfSmallAllocationsIsReturnedOnceIdle) {
    if (!kGlibcAllocator) GTEST_SKIP() << "the policy is glibc's; this build's allocator is ASan's";
    retainFreedFrameMemory();
    const long before = residentKiB();
    // 256 MiB in 4 KiB blocks, as a large JSON document's parse leaves it:
    // all from the heap, all touched; then 15 in 16 freed, the rest kept, so
    // the free memory is in holes the heap's top cannot shrink past.
    std::vector<std::unique_ptr<char[]>> blocks;
    for (int i = 0; i < 65536; ++i) {
        blocks.emplace_back(new char[4096]);
        std::memset(blocks.back().get(), 1, 4096);
    }
    EXPECT_GT(residentKiB() - before, 200 * 1024);
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        if (i % 16 != 0) blocks[i].reset();
    }
    // The watcher looks every half second; give it a few looks.
    long after = residentKiB();
    for (int i = 0; i < 50 && after - before > 64 * 1024; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        after = residentKiB();
    }
    EXPECT_LT(after - before, 64 * 1024) << "before " << before << " KiB, after " << after << " KiB";
}

}  // namespace
}  // namespace phongd
