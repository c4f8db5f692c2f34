#include "contact_lanes.h"

#include <atomic>

#include "contact_lanes_kernel.h"
#include "tumble/internal/solver_lanes.h"

namespace tumble::detail {

#if TUMBLE_LANES_AVX2
// In contact_lanes_avx2.cpp, the one source compiled for AVX2.
void solveBatchAvx2(const LaneBatch& batch, LanePoint* points, const LanePass& pass);
#endif

namespace {

void solveBatchBaseline(const LaneBatch& batch, LanePoint* points, const LanePass& pass) {
  lanes::solveBatch<xsimd::default_arch>(batch, points, pass);
}

}  // namespace

namespace {
std::atomic<LaneWidth> chosenWidth{LaneWidth::Widest};
std::atomic<std::uint64_t> batchesBuilt{0};
}  // namespace

void countLaneBatches(std::size_t batches) {
  batchesBuilt.fetch_add(batches, std::memory_order_relaxed);
}
std::uint64_t laneBatchesBuilt() { return batchesBuilt.load(std::memory_order_relaxed); }

void setLaneWidth(LaneWidth width) { chosenWidth.store(width, std::memory_order_relaxed); }
LaneWidth laneWidth() { return chosenWidth.load(std::memory_order_relaxed); }

LaneKernel baselineLaneKernel() { return &solveBatchBaseline; }

LaneKernel laneKernel() {
#if TUMBLE_LANES_AVX2
  // Asked of the processor and the system (AVX's registers must be saved on a switch), once.
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return &solveBatchAvx2;
#endif
  return &solveBatchBaseline;
}

}  // namespace tumble::detail
