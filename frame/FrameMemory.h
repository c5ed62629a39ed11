#pragma once
// Process-wide allocator policy for frame-sized buffers.
//
// Every frame allocates and frees buffers of about a megabyte (readback,
// encoder rows). glibc serves those with mmap and hands them back to the
// kernel on free, so the next frame page-faults its way through fresh memory;
// on this class of virtual machine that cost 3–5 ms a frame, more than the PNG
// encode itself. Keeping freed memory in the heap removes it. What is kept is
// bounded: buffers of 32 MiB and more (a 4096² frame) are still mapped and
// unmapped each time, and a watcher thread returns the heap's free memory to
// the kernel (malloc_trim) once the process has been idle for a moment, or at
// once when more than kMaxRetainedBytes lie free, so a burst of large requests
// (16 MiB JSON bodies, big meshes) does not stay resident after it.
#include <cstddef>

namespace phongd {

constexpr std::size_t kMaxRetainedBytes = std::size_t(256) << 20;

// Call once, early in main(), before any frame is rendered. Starts the watcher.
void retainFreedFrameMemory();

// Free heap memory the allocator holds now, over every arena: what the watcher
// looks at (for tests and logs).
std::size_t retainedFreeBytes();

}  // namespace phongd
