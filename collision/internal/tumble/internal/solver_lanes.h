#pragma once

#include <cstdint>
// Which path the contact solver's passes take: the SIMD lanes in the best build the processor
// runs (the default), in the AVX2 build on AVX2's sixteen registers, at the narrowest width, or
// one constraint at a time. All give the same bits; tests switch between them to show it.

namespace tumble::detail {

/// Sixteen: the AVX2 build where the processor has AVX2, which Widest replaces by the same
/// kernels on AVX-512VL's thirty-two registers where it has those; the baseline elsewhere.
enum class LaneWidth { Widest, Sixteen, Baseline, Scalar };

/// For every world of the process, from each world's next step on.
void setLaneWidth(LaneWidth width);
LaneWidth laneWidth();
/// Batches of constraints given to the lanes so far, by every world of the process, counted
/// once a step: a test that compares the paths needs to know the lanes took part.
std::uint64_t laneBatchesBuilt();

}  // namespace tumble::detail
