#pragma once
// Python's random.Random, bit for bit, for the one scene (pile) whose bodies were first drawn by
// it: the Mersenne Twister seeded the way CPython seeds it from an int (init_by_array over its
// 32-bit words), random() from two draws, uniform() and gauss() as CPython computes them. With
// it the catalogue builds the very bodies the scene has always had.

#include <array>
#include <cstdint>
#include <optional>

namespace tumble::catalog {

class PythonRandom {
public:
  /// random.Random(seed) for a seed below 2^32.
  explicit PythonRandom(std::uint32_t seed);
  double random();                        ///< [0, 1) with 53 random bits
  double uniform(double a, double b);     ///< a + (b - a) * random()
  double gauss(double mu, double sigma);  ///< Box-Muller, every second value cached

private:
  std::uint32_t next();
  std::array<std::uint32_t, 624> state_{};
  int index_ = 624;
  std::optional<double> gaussNext_;
};

/// Python's round(x, 3): the double nearest to x correctly rounded to 3 decimals.
double roundToThousandths(double x);

}  // namespace tumble::catalog
