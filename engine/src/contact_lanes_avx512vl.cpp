// The AVX2 lane kernel once more, compiled for AVX-512VL: the same four lanes and the same
// operations, on thirty-two vector registers instead of sixteen. A batch holds the velocities of
// eight bodies and the rows of its points, more than sixteen registers keep, so the AVX2 build
// spills and reloads them; this one keeps them. It is run only where the processor has AVX-512F
// and VL (laneKernels).
#include "contact_lanes_kernel.h"

namespace tumble::detail {

// Its own architecture tag, so that the kernels and xsimd's inline functions it instantiates,
// which carry AVX-512 encodings, are other functions than contact_lanes_avx2.cpp's: the linker
// can never hand them to a processor that has AVX2 alone.
struct Avx2On32Registers : xsimd::avx2 {
  static constexpr char const* name() noexcept { return "avx2 on avx512vl registers"; }
};

}  // namespace tumble::detail

namespace xsimd::types {
XSIMD_DECLARE_SIMD_REGISTER_ALIAS(tumble::detail::Avx2On32Registers, avx2);
}  // namespace xsimd::types

namespace tumble::detail {

LaneKernels avx2On32RegistersLaneKernels() { return lanes::kernelsFor<Avx2On32Registers>(); }

}  // namespace tumble::detail
