#pragma once
// The pieces the catalogue's scenes are made of, so that each entry reads as its geometry.

#include <functional>
#include <memory>
#include <string>

#include "scene_catalog.h"
#include "tumble/scene.h"

namespace tumble::catalog {

inline constexpr double kSceneDt = 1.0 / 60.0;  ///< s, every catalogue scene's step
inline constexpr double kG = 9.81;              ///< m/s^2, the scenes' gravity

/// A scene with gravity (0, -kG, 0), dt kSceneDt and `duration` seconds, and no bodies yet; the
/// catalogue gives it its entry's name and description.
Scene emptyScene(double duration);

/// An entry without a meter: a scene to look at, which the tests build and run for `quickDuration`.
SceneEntry toLookAt(std::string name, std::string description, std::function<Scene()> build,
                    double quickDuration = 2.0);

/// The factory of a meter that needs nothing of the run: `M` default-constructed.
template <typename M>
MeterFactory plainMeter() {
  return [](const SceneSpec&, double, double) { return std::make_unique<M>(); };
}

/// A large static box whose top face is the plane y = 0 (never an infinite plane: a box keeps
/// every contact's normal well defined).
BodyDef floorBody(const std::string& name = "floor");
/// A static box.
BodyDef staticBox(const std::string& name, const Vec3& halfExtents, const Vec3& position);
/// A dynamic cube of edge `size`, its mass left to Tumble's default (1 kg) unless given.
BodyDef cube(const std::string& name, const Vec3& position, double size = 1.0);
/// A dynamic box of `mass` kg.
BodyDef solidBox(const std::string& name, const Vec3& halfExtents, double mass,
                 const Vec3& position);
/// A dynamic solid sphere of `mass` kg.
BodyDef solidSphere(const std::string& name, double radius, double mass, const Vec3& position);
/// A dynamic solid cone of `mass` kg; `position` is its centre of mass, h/4 above the base.
BodyDef solidCone(const std::string& name, double radius, double height, double mass,
                  const Vec3& position);

/// The rotation of `angle` radians about the unit vector `axis`, built as w = cos(a/2),
/// v = axis sin(a/2) (not through Eigen's AngleAxis, whose rounding differs).
Quat aboutAxis(const Vec3& axis, double angle);
/// `v` rotated by the unit quaternion `q`: v + w t + q_vec x t with t = 2 q_vec x v.
Vec3 rotate(const Quat& q, const Vec3& v);

}  // namespace tumble::catalog
