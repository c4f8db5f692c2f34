// TUMBLE_ASSERT: on in debug and sanitizer builds, where a broken invariant must stop the run
// and say where; compiled out elsewhere, where its condition must cost nothing.

#include <gtest/gtest.h>

#include "tumble/internal/assert.h"

namespace tumble {
namespace {

#if defined(TUMBLE_CHECK_INVARIANTS)
TEST(Invariants, ABrokenOneStopsTheRunAndSaysWhere) {
  EXPECT_DEATH(TUMBLE_ASSERT(1 + 1 == 3),
               "internal invariant broken at .*invariant_test.cpp:[0-9]+: 1 \\+ 1 == 3");
  int evaluated = 0;
  TUMBLE_ASSERT(++evaluated == 1);
  EXPECT_EQ(evaluated, 1);
}
#else
TEST(Invariants, OffTheConditionIsNotEvaluated) {
  int evaluated = 0;
  TUMBLE_ASSERT(++evaluated == 1);
  EXPECT_EQ(evaluated, 0);
}
#endif

}  // namespace
}  // namespace tumble
