#pragma once
// Process-wide allocator policy for frame-sized buffers.
//
// Every frame allocates and frees buffers of about a megabyte (readback,
// encoder rows). glibc serves those with mmap and hands them back to the
// kernel on free, so the next frame page-faults its way through fresh memory;
// on this class of virtual machine that cost 3–5 ms a frame, more than the PNG
// encode itself. Keeping freed memory in the heap removes it; the price is
// that resident memory stays at its peak instead of shrinking after a large
// frame, which a service sizes for anyway (see the README's memory figures).
namespace phongd {

// Call once, early in main(), before any frame is rendered.
void retainFreedFrameMemory();

}  // namespace phongd
