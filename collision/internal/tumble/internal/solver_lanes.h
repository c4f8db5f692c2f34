#pragma once

#include <cstdint>
// Which path the contact solver's passes take: the SIMD lanes at the widest width the processor
// has (the default), at the narrowest, or one constraint at a time. All three give the same bits;
// tests switch between them to show it.

namespace tumble::detail {

enum class LaneWidth { Widest, Baseline, Scalar };

/// For every world of the process, from each world's next step on.
void setLaneWidth(LaneWidth width);
LaneWidth laneWidth();
/// Batches of constraints given to the lanes so far, by every world of the process, counted
/// once a step: a test that compares the paths needs to know the lanes took part.
std::uint64_t laneBatchesBuilt();

}  // namespace tumble::detail
