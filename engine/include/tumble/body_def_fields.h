#pragma once
// The field table of BodyDef's scalar material and motion parameters: one entry each. The shape,
// mass, pose, velocities, name and type have rules of their own (a shape's sizes, one of mass and
// density, a unit quaternion) and are handled where BodyDef is read and checked. The order is
// the order of these values in snapshots, so moving an entry changes every saved world's bytes.

#include <tuple>

#include "tumble/body.h"
#include "tumble/field_table.h"

namespace tumble {

/// A field of BodyDef holding a `Value`.
template <typename Value>
using BodyField = Field<BodyDef, Value>;

/// BodyDef's scalar fields: key, member, unit, range, storage, viewer slider (none), meaning.
inline constexpr std::tuple kBodyDefFields{
    BodyField<double>{"linear_damping",
                      &BodyDef::linearDamping,
                      "1/s",
                      Range::nonNegative(),
                      Stored::WhenChanged,
                      {},
                      "rate at which linear velocity decays"},
    BodyField<double>{"angular_damping",
                      &BodyDef::angularDamping,
                      "1/s",
                      Range::nonNegative(),
                      Stored::WhenChanged,
                      {},
                      "rate at which angular velocity decays"},
    BodyField<double>{"gravity_scale",
                      &BodyDef::gravityScale,
                      "",
                      Range::finite(),
                      Stored::WhenChanged,
                      {},
                      "multiplies the world's gravity for this body"},
    BodyField<double>{"friction",
                      &BodyDef::friction,
                      "",
                      Range::nonNegative(),
                      Stored::WhenChanged,
                      {},
                      "Coulomb coefficient"},
    BodyField<double>{"restitution",
                      &BodyDef::restitution,
                      "",
                      Range::between(0.0, 1.0),
                      Stored::WhenChanged,
                      {},
                      "0 (plastic) to 1 (elastic)"},
    BodyField<double>{"rolling_resistance",
                      &BodyDef::rollingResistance,
                      "m",
                      Range::nonNegative(),
                      Stored::WhenChanged,
                      {},
                      "the torque resisting rolling is this times the normal force"},
    BodyField<double>{
        "spinning_friction",
        &BodyDef::spinningFriction,
        "m",
        Range::nonNegative(),
        Stored::WhenChanged,
        {},
        "the torque resisting spin about the contact normal is this times the normal force"},
};

}  // namespace tumble
