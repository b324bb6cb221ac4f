#pragma once
// Large render buffers backed by transparent huge pages. A render's first touch of its
// buffers (the multisampled band, which llvmpipe clears as it allocates it, the resolved band,
// the image) costs a page fault per 4 KiB: on a virtual machine about 7 µs each, 40 ms for the
// 34 MiB of a 2048² page. Where the kernel gives huge pages on request (transparent_hugepage
// "madvise" or "always"), one fault maps 2 MiB. Advice only: where it is refused, or the
// kernel has no huge page free, the pages are 4 KiB as before. No pixel and no number depends
// on it.

#include <cstddef>
#include <cstdint>

namespace gyrophase::render {

// Advises huge pages for the 2 MiB-aligned part of [data, data + bytes) (madvise
// MADV_HUGEPAGE), which should not have been touched yet.
void AdviseHugePages(void* data, std::size_t bytes);

// Makes the next `bytes` of allocations of at most kHeapBlockBytes each on the calling thread
// come from huge pages: fixes malloc's mmap threshold at kHeapBlockBytes (glibc's documented
// maximum; by default blocks above 128 KiB are mapped afresh, and their pages faulted one by
// one), keeps freed memory in the heap (trim threshold above `bytes`), grows the heap by
// `bytes` in blocks, advises huge pages over them and frees them untouched. Call it on the
// thread that will allocate the buffers (the main thread's heap is the brk heap), before the
// allocations: memory is not touched, so the resident size does not grow until it is used.
// Process-wide for malloc: meant for a process that renders a figure and exits (the CLI).
// Returns the span of the blocks: empty where malloc refuses the threshold (another
// allocator, such as a sanitizer's) or has no memory.
struct AddressSpan {
  std::uintptr_t begin = 0;
  std::uintptr_t end = 0;
  bool Empty() const { return end <= begin; }
};
AddressSpan ReserveHugePageHeap(std::size_t bytes);

inline constexpr std::size_t kHeapBlockBytes = std::size_t{32} << 20;

}  // namespace gyrophase::render
