#pragma once
// A scene described without any engine's types, so that every engine in the benchmark builds
// exactly the same bodies: same shapes, masses, inertias, poses, velocities and materials.
// catalog::toSpec makes one from a catalogue scene, with the masses and inertias Tumble derives
// from each body's shape and mass or density.
//
// Conventions shared by every adapter:
// - metres, kilograms, seconds; y is up; gravity is `SceneSpec::gravity` (normally (0, -9.81, 0));
// - a body's frame sits at its centre of mass with its axes along the principal axes;
// - the shape sits at `shapeOffset` in that frame (only cones are offset: their centroid lies a
//   quarter of the height above the base, while the shape's own frame is at mid-height);
// - shapes in their own frame: a sphere of `radius`; a box of `halfExtents`; a cone of `radius`
//   and `height` with its axis along +y, apex at +height/2, base at -height/2;
// - mass 0 means static (immovable, infinite mass);
// - the friction and restitution of a contact are those of the pair: sqrt(mu_a mu_b) and
//   max(e_a, e_b), which is Tumble's rule; adapters reproduce it where the peer lets them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace tumble::catalog {

enum class ShapeKind { Sphere, Box, Cone };

struct BodySpec {
  std::string name;
  ShapeKind shape = ShapeKind::Box;
  double radius = 0.5;                                           // sphere, cone
  Eigen::Vector3d halfExtents = Eigen::Vector3d::Constant(0.5);  // box
  double height = 1.0;                                           // cone
  Eigen::Vector3d shapeOffset = Eigen::Vector3d::Zero();  // body frame, centre of mass to shape

  double mass = 1.0;  // kg; 0 = static
  // kg m^2, body frame; ignored if static
  Eigen::Vector3d principalInertia = Eigen::Vector3d::Ones();

  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre of mass, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();   // world
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  // world

  double friction = 0.5;
  double restitution = 0.0;
};

/// What the scene's physics needs, so a report can say which features were on and what each
/// costs when turned on needlessly.
struct SceneNeeds {
  bool contacts = true;
  bool friction = true;
  bool gyroscopic = false;   // torque-free spinning of an asymmetric body
  bool speculative = false;  // fast bodies against thin ones
};

struct SceneSpec {
  std::string name;
  std::vector<BodySpec> bodies;
  Eigen::Vector3d gravity{0.0, -9.81, 0.0};
  double duration = 10.0;  // simulated seconds
  SceneNeeds needs;
};

/// The state of one body as an engine reports it, in the conventions above.
struct BodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  // world
};

}  // namespace tumble::catalog
