#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

#include "tumble/collision/aabb.h"
#include "tumble/world.h"

namespace tumble::viewer {
namespace {

constexpr double kMaxPitch = 1.55;  // rad: just short of straight down, where yaw is lost
constexpr double kRadiansPerPixel = 0.008;
constexpr double kNear = 0.05;   // m
constexpr double kFar = 1000.0;  // m

}  // namespace

void OrbitCamera::frame(const World& world, double aspect) {
  auto boxOf = [](const Body& body) {
    return collision::computeAabb(body.shape(), body.pose() * body.colliderPose());
  };
  auto join = [](const collision::Aabb& a, const collision::Aabb& b) {
    return collision::Aabb{a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)};
  };
  collision::Aabb bounds;
  bool any = false;
  for (const bool dynamicOnly : {true, false}) {
    for (const BodyId id : world.bodyIds()) {
      const Body& body = world.body(id);
      if (dynamicOnly && !body.isDynamic()) continue;
      bounds = any ? join(bounds, boxOf(body)) : boxOf(body);
      any = true;
    }
    if (any) break;
  }
  if (!any) return;
  // What holds the moving bodies belongs in the picture too (a bin, a slope, the floor under a
  // tower), but not a floor's far edges: each static body counts as far as it lies within half
  // the moving bodies' own extent of them, on each axis (at least 0.5 m).
  const Vec3 reach = (0.5 * (bounds.max - bounds.min)).cwiseMax(Vec3::Constant(0.5));
  const collision::Aabb near{bounds.min - reach, bounds.max + reach};
  collision::Aabb framed = bounds;
  for (const BodyId id : world.bodyIds()) {
    const Body& body = world.body(id);
    if (body.isDynamic()) continue;
    const collision::Aabb box = boxOf(body);
    const collision::Aabb clipped{box.min.cwiseMax(near.min), box.max.cwiseMin(near.max)};
    if ((clipped.min.array() <= clipped.max.array()).all()) framed = join(framed, clipped);
  }
  bounds = framed;
  target_ = 0.5 * (bounds.min + bounds.max);
  yaw_ = 0.0;
  pitch_ = 0.35;
  // The nearest distance at which every corner of the bounds lies within kFill of the view's
  // half-width and half-height: a corner o (from the target) sits at depth d + o.f.
  constexpr double kFill = 0.8;
  const double tanY = kFill * std::tan(0.5 * fovY_);
  const double tanX = tanY * aspect;
  const Vec3 f = forward(), r = right(), u = up();
  double needed = 1.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? bounds.max.x() : bounds.min.x(),
                      i & 2 ? bounds.max.y() : bounds.min.y(),
                      i & 4 ? bounds.max.z() : bounds.min.z());
    const Vec3 o = corner - target_;
    needed = std::max(
        {needed, std::abs(o.dot(r)) / tanX - o.dot(f), std::abs(o.dot(u)) / tanY - o.dot(f)});
  }
  distance_ = needed;
}

void OrbitCamera::orbit(double dxPixels, double dyPixels) {
  yaw_ -= dxPixels * kRadiansPerPixel;
  pitch_ = std::clamp(pitch_ + dyPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(double dxPixels, double dyPixels, int viewportHeight) {
  // Move the target so the point under the cursor stays under it, at the target's depth.
  const double metresPerPixel =
      2.0 * distance_ * std::tan(0.5 * fovY_) / std::max(viewportHeight, 1);
  target_ += metresPerPixel * (-dxPixels * right() + dyPixels * up());
}

void OrbitCamera::zoom(double wheelSteps) {
  distance_ = std::clamp(distance_ * std::pow(0.9, wheelSteps), 0.2, 500.0);
}

Vec3 OrbitCamera::eye() const { return target_ - distance_ * forward(); }

Vec3 OrbitCamera::forward() const {
  return Vec3(-std::cos(pitch_) * std::sin(yaw_), -std::sin(pitch_),
              -std::cos(pitch_) * std::cos(yaw_));
}

Vec3 OrbitCamera::right() const { return forward().cross(Vec3::UnitY()).normalized(); }

Vec3 OrbitCamera::up() const { return right().cross(forward()); }

Eigen::Matrix4d OrbitCamera::view() const {
  const Vec3 f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fovY_);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (kFar + kNear) / (kNear - kFar);
  m(2, 3) = 2.0 * kFar * kNear / (kNear - kFar);
  m(3, 2) = -1.0;
  return m;
}

Ray OrbitCamera::rayThroughPixel(double x, double y, int width, int height) const {
  const double aspect = double(width) / std::max(height, 1);
  const double tanHalf = std::tan(0.5 * fovY_);
  const double ndcX = 2.0 * x / width - 1.0;
  const double ndcY = 1.0 - 2.0 * y / height;
  const Vec3 direction = forward() + ndcX * tanHalf * aspect * right() + ndcY * tanHalf * up();
  return {eye(), direction.normalized()};
}

std::optional<Eigen::Vector2d> OrbitCamera::project(const Vec3& point, int width,
                                                    int height) const {
  const Vec3 d = point - eye();
  const double depth = d.dot(forward());
  if (depth <= kNear) return std::nullopt;
  const double aspect = double(width) / std::max(height, 1);
  const double tanHalf = std::tan(0.5 * fovY_);
  const double ndcX = d.dot(right()) / (depth * tanHalf * aspect);
  const double ndcY = d.dot(up()) / (depth * tanHalf);
  return Eigen::Vector2d(0.5 * (ndcX + 1.0) * width, 0.5 * (1.0 - ndcY) * height);
}

}  // namespace tumble::viewer
