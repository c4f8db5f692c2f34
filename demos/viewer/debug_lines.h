#pragma once
// Overlay geometry as coloured line segments: contact points and normals, AABBs, velocity and
// angular velocity vectors, centres of mass. Built on the CPU each frame, drawn by the renderer.

#include <vector>

#include <Eigen/Core>

#include "tumble/math.h"

namespace tumble {
class World;
}

namespace tumble::viewer {

struct DebugToggles {
  bool contacts = false;           ///< points and normals (A to B)
  bool aabbs = false;              ///< from each body's shape at its pose
  bool velocities = false;         ///< linear velocity, 0.25 s of travel
  bool angularVelocities = false;  ///< angular velocity, 0.25 m per rad/s
  bool centresOfMass = false;      ///< a small cross at each body's position
};

class DebugLines {
public:
  struct Vertex {
    float x, y, z, r, g, b;
  };

  void clear() { vertices_.clear(); }
  void add(const Vec3& a, const Vec3& b, const Eigen::Vector3f& colour);
  void addCross(const Vec3& centre, double size, const Eigen::Vector3f& colour);
  void addBox(const Vec3& min, const Vec3& max, const Eigen::Vector3f& colour);
  const std::vector<Vertex>& vertices() const { return vertices_; }

private:
  std::vector<Vertex> vertices_;
};

/// Appends what `toggles` asks for in `world` to `lines`.
void collectDebugLines(const World& world, const DebugToggles& toggles, DebugLines& lines);

}  // namespace tumble::viewer
