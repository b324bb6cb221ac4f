#include "render/huge_pages.h"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace gyrophase::render {

void AdviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (start + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

AddressSpan ReserveHugePageHeap(std::size_t bytes) {
  if (bytes == 0) return {};
  // The trim threshold only ever rises (another thread's reservation must stay kept too).
  static std::mutex mutex;
  static std::size_t kept = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (mallopt(M_MMAP_THRESHOLD, static_cast<int>(kHeapBlockBytes)) == 0) return {};
    kept = std::max(kept, std::min<std::size_t>(bytes + kHeapBlockBytes, std::size_t{1} << 30));
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(kept));
  }
  // Blocks just below the threshold (from the heap, not mapped on their own), each advised by
  // itself: only heap memory is advised, wherever the blocks lie.
  constexpr std::size_t kBlock = kHeapBlockBytes - (std::size_t{1} << 20);
  // The list of blocks is allocated first, below them: nothing may lie between the last block
  // and the top of the heap, or the freed blocks would stay a free chunk apart from it.
  std::vector<void*> blocks;
  blocks.reserve(bytes / kBlock + 1);
  std::uintptr_t low = UINTPTR_MAX, high = 0;
  for (std::size_t left = bytes; left > 0;) {
    const std::size_t size = std::min(left, kBlock);
    void* block = std::malloc(size);
    if (block == nullptr) break;
    blocks.push_back(block);
    AdviseHugePages(block, size);
    low = std::min(low, reinterpret_cast<std::uintptr_t>(block));
    high = std::max(high, reinterpret_cast<std::uintptr_t>(block) + size);
    left -= size;
  }
  for (void* block : blocks) std::free(block);
  return high > low ? AddressSpan{low, high} : AddressSpan{};
}

}  // namespace gyrophase::render
