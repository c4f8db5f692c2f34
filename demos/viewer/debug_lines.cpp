#include "debug_lines.h"

#include "tumble/collision/aabb.h"
#include "tumble/world.h"

namespace tumble::viewer {
namespace {

const Eigen::Vector3f kContactColour(1.0f, 0.9f, 0.1f);
const Eigen::Vector3f kNormalColour(1.0f, 0.3f, 0.1f);
const Eigen::Vector3f kAabbColour(0.3f, 0.9f, 0.9f);
const Eigen::Vector3f kVelocityColour(0.2f, 1.0f, 0.3f);
const Eigen::Vector3f kAngularColour(1.0f, 0.3f, 1.0f);
const Eigen::Vector3f kComColour(1.0f, 1.0f, 1.0f);

constexpr double kVelocitySeconds = 0.25;     // a velocity arrow shows this much travel
constexpr double kMetresPerRadPerSec = 0.25;  // angular velocity arrow length per rad/s
constexpr double kNormalLength = 0.3;         // m

}  // namespace

void DebugLines::add(const Vec3& a, const Vec3& b, const Eigen::Vector3f& c) {
  vertices_.push_back({float(a.x()), float(a.y()), float(a.z()), c.x(), c.y(), c.z()});
  vertices_.push_back({float(b.x()), float(b.y()), float(b.z()), c.x(), c.y(), c.z()});
}

void DebugLines::addCross(const Vec3& centre, double size, const Eigen::Vector3f& colour) {
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 d = size * Vec3::Unit(axis);
    add(centre - d, centre + d, colour);
  }
}

void DebugLines::addBox(const Vec3& lo, const Vec3& hi, const Eigen::Vector3f& colour) {
  const auto corner = [&](int i) {
    return Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (!(i & bit)) add(corner(i), corner(i | bit), colour);
    }
  }
}

void collectDebugLines(const World& world, const DebugToggles& toggles, DebugLines& lines) {
  if (toggles.contacts) {
    for (const collision::Manifold& manifold : world.contacts()) {
      for (const collision::ContactPoint& point : manifold.contacts()) {
        lines.addCross(point.position, 0.04, kContactColour);
        lines.add(point.position, point.position + kNormalLength * manifold.normal, kNormalColour);
      }
    }
  }
  for (const BodyId id : world.bodyIds()) {
    const Body& body = world.body(id);
    if (toggles.aabbs) {
      const collision::Aabb box =
          collision::computeAabb(body.shape(), body.pose() * body.colliderPose());
      lines.addBox(box.min, box.max, kAabbColour);
    }
    if (!body.isDynamic()) continue;
    const Vec3& x = body.position();
    if (toggles.velocities)
      lines.add(x, x + kVelocitySeconds * body.linearVelocity(), kVelocityColour);
    if (toggles.angularVelocities) {
      lines.add(x, x + kMetresPerRadPerSec * body.angularVelocity(), kAngularColour);
    }
    if (toggles.centresOfMass) lines.addCross(x, 0.1, kComColour);
  }
}

}  // namespace tumble::viewer
