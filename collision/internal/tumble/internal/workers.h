#pragma once
// A fixed number of worker threads for loops whose iterations are independent (the collision
// stage's narrowphase pairs); the engine checks its thread count with the same function. The
// caller's results must not depend on which thread ran an iteration (each writes only its own
// slot), which is what keeps a world's state bit-identical for any thread count. oneTBB stays
// behind this header.

#include <cstddef>
#include <functional>
#include <memory>

#include "tumble/collision/collision_state.h"

namespace tumble::detail {

/// Throws tumble::Error naming `threads` unless it is 0 (every core) to collision::kMaxThreads.
void requireThreadCount(int threads);

class Workers {
public:
  Workers();
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  /// 1 runs every loop on the calling thread, 0 uses every core, n at most n threads.
  /// Throws as requireThreadCount does.
  void setThreads(int threads);
  int threads() const { return threads_; }

  /// Calls `work(begin, end)` over [0, count) in ranges of about `grain` iterations, on several
  /// threads when more than one is set and there is more than one range, else on this one. An
  /// exception from `work` reaches the caller once every range has stopped.
  void forEachRange(std::size_t count, std::size_t grain,
                    const std::function<void(std::size_t, std::size_t)>& work) const;

private:
  struct Arena;  // the oneTBB arena, made when threads are first used
  int threads_ = 1;
  std::unique_ptr<Arena> arena_;
};

}  // namespace tumble::detail
