#pragma once
// Internal invariants: a manifold's point count, pair lists in order, a live owner slot. A broken
// one is a bug in Tumble, never bad input (bad input throws tumble::Error naming the field), so
// it stops the program with the condition and where it failed. Checked in debug and sanitizer
// builds (TUMBLE_CHECK_INVARIANTS), where a test run should find such bugs; compiled out in the
// others, where the condition is not evaluated at all.

#if defined(TUMBLE_CHECK_INVARIANTS)
#include <cstdio>
#include <cstdlib>

namespace tumble::detail {
[[noreturn]] inline void invariantBroken(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "tumble: internal invariant broken at %s:%d: %s\n", file, line, condition);
  std::abort();
}
}  // namespace tumble::detail

// Variadic, so that a condition with commas in braces or template arguments needs no parentheses.
#define TUMBLE_ASSERT(...)              \
  ((__VA_ARGS__) ? static_cast<void>(0) \
                 : ::tumble::detail::invariantBroken(#__VA_ARGS__, __FILE__, __LINE__))
#else
#define TUMBLE_ASSERT(...) static_cast<void>(sizeof(__VA_ARGS__))
#endif
