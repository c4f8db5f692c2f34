// Spheres poured into an open box: the known answer is that no two solids overlap and none
// leaves the box.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "scene_builders.h"
#include "scene_families.h"

namespace tumble::catalog {
namespace {

constexpr double kRadius = 0.2;   // m
constexpr double kSpacing = 0.5;  // m between sphere centres as they start
constexpr int kLayers = 10;
constexpr double kWallHeight = 3.0;  // m
constexpr double kWallHalfThickness = 0.25;

// Half the box's inside width for a grid of `perSide` spheres a side.
double innerHalfWidth(int perSide, double spacing = kSpacing) {
  return 0.5 * spacing * perSide + 0.25;
}

int gridSide(int count) {
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count) / kLayers)));
}

// The same pseudo-random jitter on every machine and in every engine, so that the spheres do not
// stack in perfect columns.
double jitter(std::uint32_t& state, double amplitude) {
  state = state * 1664525u + 1013904223u;
  return (static_cast<double>(state >> 8) / 16777216.0 - 0.5) * 2.0 * amplitude;
}

// Penetration of spheres into each other and into the box, found through a hash grid of cells one
// diameter wide so that only neighbouring cells are compared.
class PileMeter : public Meter {
public:
  PileMeter(int firstSphere, double halfWidth, double duration)
      : first_(firstSphere), halfWidth_(halfWidth), from_(0.5 * duration) {}

  void observe(double time, const std::vector<BodyState>& states) override {
    last_ = states;
    if (time + 1e-9 < from_) return;
    const double deepest = deepestPenetration(states);
    maxPenetration_ = std::max(maxPenetration_, deepest);
    sumPenetration_ += deepest;
    ++samples_;
  }

  Measurement result() const override {
    int escapes = 0;
    double fastest = 0.0;
    for (std::size_t i = static_cast<std::size_t>(first_); i < last_.size(); ++i) {
      const Vec3& p = last_[i].position;
      const double reach = halfWidth_ + 2.0 * kWallHalfThickness + kRadius;
      if (std::abs(p.x()) > reach || std::abs(p.z()) > reach || p.y() < -kRadius) ++escapes;
      fastest = std::max(fastest, last_[i].linearVelocity.norm());
    }
    return {"penetration",
            "m",
            maxPenetration_,
            {{"mean_deepest_penetration_m", samples_ ? sumPenetration_ / samples_ : 0.0},
             {"escapes", static_cast<double>(escapes)},
             {"final_max_speed_m_per_s", fastest}}};
  }

private:
  double deepestPenetration(const std::vector<BodyState>& states) {
    const double cell = 2.0 * kRadius;
    auto key = [cell](const Vec3& p, int dx, int dy, int dz) {
      const auto ix = static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx;
      const auto iy = static_cast<std::int64_t>(std::floor(p.y() / cell)) + dy;
      const auto iz = static_cast<std::int64_t>(std::floor(p.z() / cell)) + dz;
      return (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791);
    };
    grid_.clear();
    double deepest = 0.0;
    for (std::size_t i = static_cast<std::size_t>(first_); i < states.size(); ++i) {
      const Vec3& p = states[i].position;
      // Against the floor (top face y = 0) and the four inner wall faces.
      deepest = std::max({deepest, kRadius - p.y(), std::abs(p.x()) + kRadius - halfWidth_,
                          std::abs(p.z()) + kRadius - halfWidth_});
      grid_.emplace(key(p, 0, 0, 0), i);
    }
    for (std::size_t i = static_cast<std::size_t>(first_); i < states.size(); ++i) {
      const Vec3& p = states[i].position;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto range = grid_.equal_range(key(p, dx, dy, dz));
            for (auto it = range.first; it != range.second; ++it) {
              if (it->second <= i) continue;
              const double gap = (states[it->second].position - p).norm() - 2.0 * kRadius;
              deepest = std::max(deepest, -gap);
            }
          }
    }
    return deepest;
  }

  int first_;
  double halfWidth_, from_;
  std::unordered_multimap<std::int64_t, std::size_t> grid_;
  std::vector<BodyState> last_;
  double maxPenetration_ = 0.0, sumPenetration_ = 0.0;
  int samples_ = 0;
};

// `count` spheres in layers `spacing` apart, the lowest centred `firstHeight` above the floor,
// nudged sideways by up to `nudge`, in an open box that fits the grid.
Scene pile(int count, double spacing, double firstHeight, double nudge) {
  Scene scene = emptyScene(3.0);
  const int side = gridSide(count);
  const double half = innerHalfWidth(side, spacing);
  scene.bodies.push_back(floorBody("ground"));
  const double wallY = 0.5 * kWallHeight;
  const double wallX = half + kWallHalfThickness;
  const Vec3 sideWall(kWallHalfThickness, wallY, wallX + kWallHalfThickness);
  const Vec3 endWall(half, wallY, kWallHalfThickness);
  scene.bodies.push_back(staticBox("wall-left", sideWall, Vec3(-wallX, wallY, 0.0)));
  scene.bodies.push_back(staticBox("wall-right", sideWall, Vec3(wallX, wallY, 0.0)));
  scene.bodies.push_back(staticBox("wall-back", endWall, Vec3(0.0, wallY, -wallX)));
  scene.bodies.push_back(staticBox("wall-front", endWall, Vec3(0.0, wallY, wallX)));
  std::uint32_t seed = 12345u;
  const double corner = -0.5 * spacing * (side - 1);
  for (int n = 0; n < count; ++n) {
    const int layer = n / (side * side), row = (n / side) % side, column = n % side;
    const Vec3 position(corner + column * spacing + jitter(seed, nudge),
                        firstHeight + layer * spacing,
                        corner + row * spacing + jitter(seed, nudge));
    scene.bodies.push_back(solidSphere("sphere-" + std::to_string(n), kRadius, 1.0, position));
  }
  return scene;
}

constexpr int kPileCount = 1000;

}  // namespace

Scene spherePile(int count) { return pile(count, kSpacing, 0.5, 0.05); }

Scene restingSpherePile(int count) {
  // 5 mm gaps between layers: every sphere touches within the first steps.
  return pile(count, 2.0 * kRadius + 0.005, kRadius + 0.0025, 0.002);
}

std::vector<SceneEntry> pileScenes() {
  std::vector<SceneEntry> entries;
  entries.push_back({
      .name = "spherepile",
      .description = "1,000 spheres r 0.2 m poured into an open box on the floor",
      .build = [] { return spherePile(kPileCount); },
      .quickDuration = 1.5,
      .needs = {},
      .makeMeter =
          [](const SceneSpec&, double, double duration) {
            return std::make_unique<PileMeter>(5, innerHalfWidth(gridSide(kPileCount)), duration);
          },
      .answer = "1,000 spheres r 0.2 m poured into an open box: no overlap, none leaves the box",
      // Soft contacts under a pile's weight sink by millimetres; a tenth of the radius would be
      // spheres visibly passing into each other.
      .tolerance = 0.02,
      // A quarter of the radius: spheres visibly inside each other.
      .peerTolerance = 0.05,
  });
  return entries;
}

}  // namespace tumble::catalog
