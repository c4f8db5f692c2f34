#pragma once
// A rigid body: its definition (what a caller fills in) and its state (what the world integrates).

#include <optional>
#include <string>

#include "tumble/collision/collision_world.h"
#include "tumble/collision/shape.h"
#include "tumble/mass_properties.h"
#include "tumble/math.h"

namespace tumble {

namespace detail {
class ImpulseSolver;
class SnapshotCodec;
}  // namespace detail

/// How a body moves.
enum class BodyType {
  Static,     ///< never moves; infinite mass
  Kinematic,  ///< moves by its velocity only; infinite mass, unaffected by forces and contacts
  Dynamic,    ///< moves under forces, impulses and gravity
};

/// Everything needed to create a body. Give at most one of `mass`, `density` and
/// `massProperties`; with none, a dynamic body weighs 1 kg.
struct BodyDef {
  BodyType type = BodyType::Dynamic;          ///< static, kinematic or dynamic
  std::string name;                           ///< for messages, scenes and CSV output
  collision::Shape shape = collision::Box{};  ///< a 1 m cube unless told otherwise
  MassDistribution massDistribution = MassDistribution::Solid;  ///< solid, or a sphere's thin shell
  std::optional<double> mass;                                   ///< kg
  std::optional<double> density;                                ///< kg/m^3
  std::optional<MassProperties> massProperties;  ///< overrides the shape's own inertia
  Vec3 position = Vec3::Zero();                  ///< m, of the centre of mass
  Quat orientation = Quat::Identity();           ///< body to world, unit norm
  Vec3 linearVelocity = Vec3::Zero();            ///< m/s, world
  Vec3 angularVelocity = Vec3::Zero();           ///< rad/s, world
  double linearDamping = 0.0;                    ///< 1/s
  double angularDamping = 0.0;                   ///< 1/s
  double gravityScale = 1.0;                     ///< unitless
  double friction = 0.5;                         ///< Coulomb coefficient, unitless
  double restitution = 0.0;                      ///< 0 (plastic) to 1 (elastic)
  /// m: how far ahead of the contact the normal force acts against rolling (torque = this x N);
  /// 0 rolls forever on a flat floor, a few millimetres is rubber on concrete.
  double rollingResistance = 0.0;
  /// m: the torque resisting spin about the contact normal is this x N; 0 spins freely.
  double spinningFriction = 0.0;
  std::uint32_t collisionGroup = 1;                     ///< the categories it belongs to (bits)
  std::uint32_t collisionMask = collision::kAllGroups;  ///< the categories it touches (bits)
};

/// Throws tumble::Error naming the first field World::createBody would refuse (a shape's size,
/// a position, a range in kBodyDefFields, the name, the mass); returns when it would accept it.
void validate(const BodyDef& def);

/// A body's state, read-only to callers: change it through World so that every change is checked.
class Body {
public:
  BodyType type() const { return type_; }                        ///< static, kinematic or dynamic
  bool isDynamic() const { return type_ == BodyType::Dynamic; }  ///< moved by forces and contacts
  const std::string& name() const { return name_; }              ///< as given in its BodyDef
  const collision::Shape& shape() const { return shape_; }       ///< sizes in m, shape frame
  /// Where the shape's own frame sits relative to the centre of mass (a cone's is offset).
  const Pose& colliderPose() const { return colliderPose_; }

  const Vec3& position() const { return position_; }        ///< m, centre of mass
  const Quat& orientation() const { return orientation_; }  ///< body to world
  /// m and unit quaternion, of the COM
  Pose pose() const { return {position_, orientation_}; }
  const Vec3& linearVelocity() const { return linearVelocity_; }    ///< m/s, world
  const Vec3& angularVelocity() const { return angularVelocity_; }  ///< rad/s, world
  /// m/s: the velocity of the material point at `worldPoint`.
  Vec3 velocityAt(const Vec3& worldPoint) const {
    return linearVelocity_ + angularVelocity_.cross(worldPoint - position_);
  }

  double mass() const { return mass_; }                ///< kg; 0 for static and kinematic bodies
  double inverseMass() const { return inverseMass_; }  ///< 1/kg
  const Vec3& principalInertia() const { return principalInertia_; }      ///< kg m^2, body frame
  const Vec3& inverseInertiaBody() const { return inverseInertiaBody_; }  ///< diagonal, body frame
  /// R I_b^-1 R^T, refreshed whenever the orientation changes.
  const Mat3& inverseInertiaWorld() const { return inverseInertiaWorld_; }
  /// R I_b R^T (kg m^2); zero for bodies that do not respond to torque.
  Mat3 inertiaWorld() const;
  /// True when all three principal moments are equal, so the gyroscopic term vanishes.
  bool hasIsotropicInertia() const { return isotropic_; }

  /// True while the body's island sleeps: it is not simulated and its velocities are zero.
  bool isAsleep() const { return asleep_; }
  const Vec3& force() const { return force_; }    ///< N, accumulated since the last step
  const Vec3& torque() const { return torque_; }  ///< N m, about the centre of mass

  double linearDamping() const { return linearDamping_; }    ///< 1/s
  double angularDamping() const { return angularDamping_; }  ///< 1/s
  double gravityScale() const { return gravityScale_; }      ///< unitless multiple of gravity
  double friction() const { return friction_; }              ///< Coulomb coefficient, unitless
  double restitution() const { return restitution_; }        ///< 0 (plastic) to 1 (elastic)
  double rollingResistance() const { return rollingResistance_; }  ///< m, see BodyDef
  double spinningFriction() const { return spinningFriction_; }    ///< m, see BodyDef

  /// The body's collider in the world's collision module.
  collision::ColliderId collider() const { return collider_; }

  double kineticEnergy() const;  ///< J
  Vec3 linearMomentum() const;   ///< kg m/s
  Vec3 angularMomentum() const;  ///< kg m^2/s about the world origin

private:
  friend class World;
  friend class detail::ImpulseSolver;
  friend class detail::SnapshotCodec;
  static Body fromDef(const BodyDef& def);  // validates; throws tumble::Error
  // The values kBodyDefFields describes, from and to a BodyDef, so that code walking the table
  // can reach a body's copies of them.
  void setScalars(const BodyDef& def);
  void getScalars(BodyDef& def) const;
  void refreshWorldInertia();

  BodyType type_ = BodyType::Dynamic;
  std::string name_;
  collision::Shape shape_;
  Pose colliderPose_;
  collision::ColliderId collider_ = 0;
  std::uint32_t collisionGroup_ = 1;
  std::uint32_t collisionMask_ = collision::kAllGroups;

  Vec3 position_ = Vec3::Zero();
  Quat orientation_ = Quat::Identity();
  Vec3 linearVelocity_ = Vec3::Zero();
  Vec3 angularVelocity_ = Vec3::Zero();

  double mass_ = 0.0;
  double inverseMass_ = 0.0;
  Vec3 principalInertia_ = Vec3::Zero();
  Vec3 inverseInertiaBody_ = Vec3::Zero();
  Mat3 inverseInertiaWorld_ = Mat3::Zero();
  bool isotropic_ = true;

  Vec3 force_ = Vec3::Zero();
  Vec3 torque_ = Vec3::Zero();

  double linearDamping_ = 0.0;
  double angularDamping_ = 0.0;
  double gravityScale_ = 1.0;
  double friction_ = 0.5;
  double restitution_ = 0.0;
  double rollingResistance_ = 0.0;
  bool asleep_ = false;
  double restingTime_ = 0.0;  // s the body has stayed below the sleep speeds
  double spinningFriction_ = 0.0;
};

}  // namespace tumble
