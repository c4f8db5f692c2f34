#include "tumble/internal/workers.h"

#include <algorithm>
#include <string>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "tumble/error.h"

namespace tumble::detail {

struct Workers::Arena {
  tbb::task_arena arena;
  // More threads than cores would only wait for one another (and oneTBB warns of each request
  // past its pool), so a count above the machine's is the machine's.
  explicit Arena(int threads)
      : arena(threads == 0 ? tbb::task_arena::automatic
                           : std::min(threads, tbb::info::default_concurrency())) {}
};

void requireThreadCount(int threads) {
  if (threads < 0 || threads > collision::kMaxThreads) {
    throwField("threads", threads,
               "must be a whole number from 0 (every core) to " +
                   std::to_string(collision::kMaxThreads));
  }
}

Workers::Workers() = default;
Workers::~Workers() = default;

void Workers::setThreads(int threads) {
  requireThreadCount(threads);
  if (threads == threads_) return;  // an arena exists exactly when threads_ is not 1
  threads_ = threads;
  arena_.reset();
  if (threads != 1) arena_ = std::make_unique<Arena>(threads);
}

void Workers::forEachRange(std::size_t count, std::size_t grain,
                           const std::function<void(std::size_t, std::size_t)>& work) const {
  if (count == 0) return;
  if (!arena_ || count <= grain) {
    work(0, count);
    return;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { work(r.begin(), r.end()); });
  });
}

}  // namespace tumble::detail
