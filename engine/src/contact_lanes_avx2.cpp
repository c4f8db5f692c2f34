// The lane kernel on AVX2's four double lanes. Only this source is compiled for AVX2, and it is
// run only where the processor has it (laneKernels).
#include "contact_lanes_kernel.h"

namespace tumble::detail {

LaneKernels avx2LaneKernels() { return lanes::kernelsFor<xsimd::avx2>(); }

}  // namespace tumble::detail
