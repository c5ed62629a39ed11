#include "FrameMemory.h"

#include <malloc.h>

namespace phongd {

void retainFreedFrameMemory() {
    // 32 MiB is glibc's largest mmap threshold on 64-bit: anything smaller
    // comes from the heap. The trim threshold keeps up to 512 MiB of freed
    // heap instead of returning it after each frame.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
}

}  // namespace phongd
