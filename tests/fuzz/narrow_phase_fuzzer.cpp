// libFuzzer target: bytes decoded into two shapes, two poses and a margin for the narrowphase.

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/fuzz_checks.h"

namespace {

using namespace tumble;

// Sizes from 1 mm to 1 km, log-spaced, so the fuzzer explores scale rather than bit patterns.
double size(FuzzedDataProvider& in) {
  return std::exp(in.ConsumeFloatingPointInRange<double>(std::log(1e-3), std::log(1e3)));
}

collision::Shape shape(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: return collision::Sphere{size(in)};
    case 1: return collision::Box{Vec3(size(in), size(in), size(in))};
    default: return collision::Cone{size(in), size(in)};
  }
}

Pose pose(FuzzedDataProvider& in, double reach) {
  Pose p;
  for (int i = 0; i < 3; ++i) p.position[i] = in.ConsumeFloatingPointInRange<double>(-reach, reach);
  Quat q(in.ConsumeFloatingPointInRange<double>(-1, 1),
         in.ConsumeFloatingPointInRange<double>(-1, 1),
         in.ConsumeFloatingPointInRange<double>(-1, 1),
         in.ConsumeFloatingPointInRange<double>(-1, 1));
  p.orientation = q.norm() > 1e-6 ? q.normalized() : Quat::Identity();
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const collision::Shape a = shape(in), b = shape(in);
  const Pose poseA = pose(in, 10.0);
  Pose poseB = pose(in, 10.0);
  if (in.ConsumeBool()) poseB.position = poseA.position;  // coincident centres
  const double margin = in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
  const std::string problem = tumble::testing::checkContact(a, poseA, b, poseB, margin);
  if (!problem.empty()) {
    std::fprintf(stderr, "narrowphase fuzzer: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
