#include "tumble/body.h"

#include <cmath>
#include <string>

#include "field_checks.h"
#include "tumble/body_def_fields.h"
#include "tumble/error.h"
#include "tumble/internal/validation.h"

namespace tumble {

using collision::detail::requireFinite;
using collision::detail::requirePosition;
using collision::detail::requireUnitQuaternion;
namespace {

MassProperties resolveMass(const BodyDef& def) {
  const int given = int(def.mass.has_value()) + int(def.density.has_value()) +
                    int(def.massProperties.has_value());
  if (given > 1) {
    throw Error("mass, density, mass_properties: give at most one of them");
  }
  if (def.massProperties) {
    validate(*def.massProperties);
    return *def.massProperties;
  }
  if (def.density) {
    return massPropertiesFromDensity(def.shape, def.massDistribution, *def.density);
  }
  return massPropertiesOf(def.shape, def.massDistribution, def.mass.value_or(1.0));
}

// Everything createBody refuses, checked in one place; returns the mass properties a dynamic
// body gets, so that they are worked out once.
MassProperties checkedMass(const BodyDef& def) {
  collision::validate(def.shape);
  requirePosition(def.position, "position");
  requireFinite(def.linearVelocity, "linear_velocity");
  requireFinite(def.angularVelocity, "angular_velocity");
  requireUnitQuaternion(def.orientation, "orientation");
  detail::checkFields(kBodyDefFields, def);
  collision::detail::requireName(def.name, "name");
  return def.type == BodyType::Dynamic ? resolveMass(def) : MassProperties{};
}

}  // namespace

void validate(const BodyDef& def) { checkedMass(def); }

void Body::setScalars(const BodyDef& def) {
  linearDamping_ = def.linearDamping;
  angularDamping_ = def.angularDamping;
  gravityScale_ = def.gravityScale;
  friction_ = def.friction;
  restitution_ = def.restitution;
  rollingResistance_ = def.rollingResistance;
  spinningFriction_ = def.spinningFriction;
}

void Body::getScalars(BodyDef& def) const {
  def.linearDamping = linearDamping_;
  def.angularDamping = angularDamping_;
  def.gravityScale = gravityScale_;
  def.friction = friction_;
  def.restitution = restitution_;
  def.rollingResistance = rollingResistance_;
  def.spinningFriction = spinningFriction_;
}

Body Body::fromDef(const BodyDef& def) {
  const MassProperties props = checkedMass(def);
  Body body;
  body.type_ = def.type;
  body.name_ = def.name;
  body.shape_ = def.shape;
  // The body's origin is its centre of mass, so the shape's frame sits at minus its centroid.
  body.colliderPose_.position = -collision::centroid(def.shape);
  body.position_ = def.position;
  body.orientation_ = def.orientation.normalized();
  body.setScalars(def);
  body.collisionGroup_ = def.collisionGroup;
  body.collisionMask_ = def.collisionMask;

  if (def.type == BodyType::Dynamic) {
    body.mass_ = props.mass;
    body.inverseMass_ = 1.0 / props.mass;
    body.principalInertia_ = props.principalInertia;
    body.inverseInertiaBody_ = props.principalInertia.cwiseInverse();
    const Vec3& m = props.principalInertia;
    body.isotropic_ = m.x() == m.y() && m.y() == m.z();
  }
  if (def.type != BodyType::Static) {
    body.linearVelocity_ = def.linearVelocity;
    body.angularVelocity_ = def.angularVelocity;
  }
  body.refreshWorldInertia();
  return body;
}

void Body::refreshWorldInertia() {
  if (isotropic_) {
    // R (c 1) R^T = c 1: no rotation needed, and none of its round-off.
    inverseInertiaWorld_ = Mat3::Identity() * inverseInertiaBody_.x();
    return;
  }
  const Mat3 rotation = orientation_.toRotationMatrix();
  inverseInertiaWorld_ = rotation * inverseInertiaBody_.asDiagonal() * rotation.transpose();
}

Mat3 Body::inertiaWorld() const {
  const Mat3 rotation = orientation_.toRotationMatrix();
  return rotation * principalInertia_.asDiagonal() * rotation.transpose();
}

double Body::kineticEnergy() const {
  const Vec3 bodyOmega = orientation_.conjugate() * angularVelocity_;
  return 0.5 * mass_ * linearVelocity_.squaredNorm() +
         0.5 * bodyOmega.dot(principalInertia_.cwiseProduct(bodyOmega));
}

Vec3 Body::linearMomentum() const { return mass_ * linearVelocity_; }

Vec3 Body::angularMomentum() const {
  const Vec3 bodyOmega = orientation_.conjugate() * angularVelocity_;
  const Vec3 spin = orientation_ * principalInertia_.cwiseProduct(bodyOmega);
  return position_.cross(linearMomentum()) + spin;
}

}  // namespace tumble
