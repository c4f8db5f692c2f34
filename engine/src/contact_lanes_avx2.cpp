// The lane kernel on AVX2's four double lanes. Only this source is compiled for AVX2, and it is
// run only where the processor has it (laneKernel).
#include "contact_lanes_kernel.h"

namespace tumble::detail {

void solveBatchAvx2(const LaneBatch& batch, LanePoint* points, const LanePass& pass) {
  lanes::solveBatch<xsimd::avx2>(batch, points, pass);
}

}  // namespace tumble::detail
