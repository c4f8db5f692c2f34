// A seeded, bounded fuzzer for the narrowphase: random shape pairs with sizes from 1 mm to 1 km,
// random poses including coincident centres and deep overlaps. Every result must be no contact or
// a manifold with a unit normal and finite points and depths; nothing may throw or crash.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "support/fuzz_checks.h"

namespace tumble::testing {
namespace {

// Every pair runs however slow the build is: a time cap would let a sanitizer build test less
// than the count this file promises.
constexpr int kPairs = 100000;

class PairGenerator {
public:
  explicit PairGenerator(std::uint64_t seed) : random_(seed) {}

  double size() { return std::exp(uniform(std::log(1e-3), std::log(1e3))); }

  collision::Shape shape() {
    switch (std::uniform_int_distribution<int>(0, 2)(random_)) {
      case 0: return collision::Sphere{size()};
      case 1: {
        // Flat plates and needles as well as cubes.
        if (chance(0.5)) return collision::Box{Vec3::Constant(size())};
        return collision::Box{Vec3(size(), size(), size())};
      }
      default: return collision::Cone{size(), size()};
    }
  }

  Quat rotation() {
    switch (std::uniform_int_distribution<int>(0, 3)(random_)) {
      case 0: return Quat::Identity();
      case 1: {  // a quarter or half turn: faces and edges exactly aligned
        const Vec3 axes[] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
        const double angle = std::uniform_int_distribution<int>(1, 3)(random_) * std::acos(0.0);
        return Quat(
            Eigen::AngleAxisd(angle, axes[std::uniform_int_distribution<int>(0, 2)(random_)]));
      }
      default: {
        std::normal_distribution<double> n;
        Quat q(n(random_), n(random_), n(random_), n(random_));
        return q.norm() > 1e-6 ? q.normalized() : Quat::Identity();
      }
    }
  }

  // A rough radius, to place B near A's surface, inside it, or on its centre.
  static double extent(const collision::Shape& s) {
    if (const auto* sphere = std::get_if<collision::Sphere>(&s)) return sphere->radius;
    if (const auto* box = std::get_if<collision::Box>(&s)) return box->halfExtents.norm();
    const auto& cone = std::get<collision::Cone>(s);
    return std::hypot(cone.radius, cone.height / 2.0);
  }

  void pair(collision::Shape& a, Pose& poseA, collision::Shape& b, Pose& poseB, double& margin) {
    a = shape();
    b = shape();
    poseA = {Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * (chance(0.2) ? 1e3 : 1.0),
             rotation()};
    poseB.orientation = chance(0.1) ? poseA.orientation : rotation();
    const double reach = extent(a) + extent(b);
    Vec3 offset(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    switch (std::uniform_int_distribution<int>(0, 4)(random_)) {
      case 0: offset.setZero(); break;                                // coincident centres
      case 1: offset *= 1e-9 * reach; break;                          // nearly coincident
      case 2: offset *= 0.1 * std::min(extent(a), extent(b)); break;  // deep overlap
      case 3: offset *= reach; break;                                 // around touching
      default: offset *= 3.0 * reach; break;                          // mostly apart
    }
    poseB.position = poseA.position + offset;
    const int m = std::uniform_int_distribution<int>(0, 2)(random_);
    margin = m == 0 ? 0.0 : m == 1 ? 0.02 : 0.1 * reach;
  }

private:
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random_);
  }
  bool chance(double p) { return std::bernoulli_distribution(p)(random_); }
  std::mt19937_64 random_;
};

TEST(ModuleNarrowPhaseFuzz, RandomPairsGiveUnitNormalsAndFinitePoints) {
  PairGenerator generator(11);
  int done = 0, contacts = 0, failures = 0;
  for (; done < kPairs; ++done) {
    collision::Shape a, b;
    Pose poseA, poseB;
    double margin = 0.0;
    generator.pair(a, poseA, b, poseB, margin);
    const std::string problem = checkContact(a, poseA, b, poseB, margin);
    if (!problem.empty() && ++failures <= 5) ADD_FAILURE() << "pair " << done << ": " << problem;
    if (problem.empty() && collision::collide(a, poseA, b, poseB, margin)) ++contacts;
  }
  EXPECT_EQ(failures, 0);
  // The mix must include plenty of real contacts, or the check proves little.
  EXPECT_GT(contacts, done / 4);
  std::printf("narrowphase fuzz: %d pairs, %d in contact\n", done, contacts);
}

}  // namespace
}  // namespace tumble::testing
