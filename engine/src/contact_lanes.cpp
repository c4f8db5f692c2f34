#include "contact_lanes.h"

#include <atomic>

#include "contact_lanes_kernel.h"
#include "tumble/internal/solver_lanes.h"

namespace tumble::detail {

#if TUMBLE_LANES_AVX2
// In contact_lanes_avx2.cpp, the one source compiled for AVX2.
LaneKernels avx2LaneKernels();
#endif
#if TUMBLE_LANES_AVX512VL
// In contact_lanes_avx512vl.cpp, the one source compiled for AVX-512VL.
LaneKernels avx2On32RegistersLaneKernels();
#endif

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

LaneKernels baselineLaneKernels() { return lanes::kernelsFor<xsimd::default_arch>(); }

LaneKernels sixteenRegisterLaneKernels() {
#if TUMBLE_LANES_AVX2
  // Asked of the processor and the system (AVX's registers must be saved on a switch), once.
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return avx2LaneKernels();
#endif
  return baselineLaneKernels();
}

LaneKernels laneKernels() {
#if TUMBLE_LANES_AVX512VL
  static const bool avx512vl =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  if (avx512vl) return avx2On32RegistersLaneKernels();
#endif
  return sixteenRegisterLaneKernels();
}

}  // namespace tumble::detail
