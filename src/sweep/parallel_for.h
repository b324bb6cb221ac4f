#pragma once
// ParallelFor(count, jobs, body): body(i) for every i in [0, count), on min(jobs, count)
// threads (the calling one among them) that take the next index from a shared atomic counter.
// body must write only what belongs to its index. The first exception (by index) that body
// throws is rethrown after every thread has finished; indices above it are skipped once it is
// known (those below still run, so the exception rethrown is the same for any `jobs`).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace gyrophase::sweep {

template <typename Body>
void ParallelFor(std::size_t count, int jobs, const Body& body) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> failed_at{std::numeric_limits<std::size_t>::max()};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto work = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count || i > failed_at.load()) return;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (i < failed_at.load()) {
          failed_at.store(i);
          failure = std::current_exception();
        }
      }
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(count, static_cast<std::size_t>(std::max(jobs, 1)));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace gyrophase::sweep
