#include "python_random.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace tumble::catalog {
namespace {

constexpr int kN = 624;
constexpr int kM = 397;

}  // namespace

PythonRandom::PythonRandom(std::uint32_t seed) {
  // init_genrand(19650218), then init_by_array with the seed's single 32-bit word, as CPython's
  // random_seed does for a small non-negative int.
  state_[0] = 19650218u;
  for (int i = 1; i < kN; ++i)
    state_[i] =
        1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
  const std::uint32_t key[1] = {seed};
  constexpr int keyLength = 1;
  int i = 1, j = 0;
  for (int k = kN; k > 0; --k) {
    state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1664525u)) + key[j] +
                static_cast<std::uint32_t>(j);
    ++i;
    ++j;
    if (i >= kN) {
      state_[0] = state_[kN - 1];
      i = 1;
    }
    if (j >= keyLength) j = 0;
  }
  for (int k = kN - 1; k > 0; --k) {
    state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1566083941u)) -
                static_cast<std::uint32_t>(i);
    ++i;
    if (i >= kN) {
      state_[0] = state_[kN - 1];
      i = 1;
    }
  }
  state_[0] = 0x80000000u;
  index_ = kN;
}

std::uint32_t PythonRandom::next() {
  constexpr std::uint32_t kMatrixA = 0x9908b0dfu, kUpper = 0x80000000u, kLower = 0x7fffffffu;
  if (index_ >= kN) {
    for (int k = 0; k < kN; ++k) {
      const std::uint32_t y = (state_[k] & kUpper) | (state_[(k + 1) % kN] & kLower);
      state_[k] = state_[(k + kM) % kN] ^ (y >> 1) ^ ((y & 1u) ? kMatrixA : 0u);
    }
    index_ = 0;
  }
  std::uint32_t y = state_[index_++];
  y ^= y >> 11;
  y ^= (y << 7) & 0x9d2c5680u;
  y ^= (y << 15) & 0xefc60000u;
  y ^= y >> 18;
  return y;
}

double PythonRandom::random() {
  const std::uint32_t a = next() >> 5, b = next() >> 6;
  return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

double PythonRandom::uniform(double a, double b) { return a + (b - a) * random(); }

double PythonRandom::gauss(double mu, double sigma) {
  double z;
  if (gaussNext_) {
    z = *gaussNext_;
    gaussNext_.reset();
  } else {
    const double x2pi = random() * (2.0 * std::numbers::pi);
    const double g2rad = std::sqrt(-2.0 * std::log(1.0 - random()));
    z = std::cos(x2pi) * g2rad;
    gaussNext_ = std::sin(x2pi) * g2rad;
  }
  return mu + z * sigma;
}

double roundToThousandths(double x) {
  // printf rounds the exact binary value correctly, as Python's round does through dtoa.
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", x);
  return std::strtod(text, nullptr);
}

}  // namespace tumble::catalog
