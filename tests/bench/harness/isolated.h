#pragma once
// Runs a piece of work in a child process, so that an engine that crashes or hangs costs one
// row of results instead of the whole sweep.

#include <functional>
#include <string>

namespace bench {

struct ChildOutcome {
  bool ok = false;      // the child finished and returned its text
  std::string text;     // what `work` returned, when ok
  std::string failure;  // otherwise: how the child ended, e.g. "crashed: signal 11"
};

/// Forks, runs `work` in the child with a limit of `timeLimitSeconds` of wall time, and returns
/// the text it produced.
ChildOutcome runInChild(const std::function<std::string()>& work, unsigned timeLimitSeconds);

}  // namespace bench
