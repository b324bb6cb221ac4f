// render/huge_pages.h: the advice reaches the kernel, and a reserved heap serves the next large
// allocations. Oracle: the kernel's own account of each mapping (/proc/self/smaps: "hg" in
// VmFlags marks MADV_HUGEPAGE). Its own test binary: the reservation changes malloc's
// thresholds for the whole process. Under a sanitizer's allocator (which ignores mallopt) the
// reservation is empty by contract, and its test is skipped.
#include "render/huge_pages.h"

#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace gyrophase::render {
namespace {

// The VmFlags of the mapping that contains `address`, from /proc/self/smaps ("" if none).
std::string VmFlagsAt(std::uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = address >= lo && address < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

bool Advised(std::uintptr_t address) { return VmFlagsAt(address).find(" hg") != std::string::npos; }

// Whether this kernel takes the advice at all (it refuses it without transparent huge pages).
bool KernelTakesHugePageAdvice() {
  constexpr std::size_t kBytes = std::size_t{4} << 20;
  void* region = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) return false;
  const auto start = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned =
      (start + (std::size_t{2} << 20) - 1) & ~((std::size_t{2} << 20) - 1);
  const bool taken =
      madvise(reinterpret_cast<void*>(aligned), std::size_t{2} << 20, MADV_HUGEPAGE) == 0;
  munmap(region, kBytes);
  return taken;
}

TEST(HugePages, TheAdviceCoversTheAlignedPartOnly) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  void* region =
      mmap(nullptr, 9 * kMiB, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(region, MAP_FAILED);
  const auto start = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned = (start + 2 * kMiB - 1) & ~(2 * kMiB - 1);
  if (!KernelTakesHugePageAdvice()) GTEST_SKIP() << "this kernel has no transparent huge pages";
  AdviseHugePages(region, 9 * kMiB);
  EXPECT_TRUE(Advised(aligned));
  EXPECT_TRUE(Advised(aligned + 4 * kMiB));
  if (aligned > start) {
    EXPECT_FALSE(Advised(start)) << "the unaligned head is left as it is";
  }
  munmap(region, 9 * kMiB);
}

TEST(HugePages, AReservedHeapServesTheNextLargeAllocations) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (!KernelTakesHugePageAdvice()) GTEST_SKIP() << "this kernel has no transparent huge pages";
  const AddressSpan span = ReserveHugePageHeap(40 * kMiB);
  if (span.Empty()) GTEST_SKIP() << "malloc refuses the threshold (a sanitizer's allocator)";
  EXPECT_GE(span.end - span.begin, 40 * kMiB);
  // A render's buffers: a 16 MiB multisampled band, a 16 MiB image (as llvmpipe and the
  // renderer allocate them: aligned, and a vector's bytes).
  void* band = nullptr;
  ASSERT_EQ(posix_memalign(&band, 64, 16 * kMiB), 0);
  void* image = std::malloc(16 * kMiB);
  ASSERT_NE(image, nullptr);
  for (void* p : {band, image}) {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    EXPECT_GE(at, span.begin);
    EXPECT_LE(at + 16 * kMiB, span.end);
    EXPECT_TRUE(Advised(at + 8 * kMiB)) << VmFlagsAt(at + 8 * kMiB);
  }
  std::free(image);
  std::free(band);
}

}  // namespace
}  // namespace gyrophase::render
