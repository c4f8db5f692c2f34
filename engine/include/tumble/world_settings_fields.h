#pragma once
// The field table of WorldSettings: one entry per setting. Its order is the order of the settings
// in snapshots (and so in stateHash: moving an entry changes every saved world's bytes), scene
// files, --help and docs/api.md. A new setting is one entry here and its member, with its
// default, in WorldSettings; it then gets its scene key, check, flag and docs row. A stored
// one also adds snapshot bytes, so it goes with a new kSnapshotVersion.

#include <tuple>

#include "tumble/collision/collision_world.h"
#include "tumble/field_table.h"
#include "tumble/world_settings.h"

namespace tumble {

/// A field of WorldSettings holding a `Value`.
template <typename Value>
using SettingField = Field<WorldSettings, Value>;

/// Every WorldSettings field: key, member, unit, range, storage, viewer slider, meaning.
inline constexpr std::tuple kWorldSettingsFields{
    SettingField<Vec3>{"gravity", &WorldSettings::gravity, "m/s^2", Range::finite(), Stored::Always, {},
                       "acceleration of every body with gravity scale 1"},
    SettingField<int>{"substeps", &WorldSettings::substeps, "", Range::between(1, kMaxSubsteps), Stored::Always,
                      {1, 32}, "each step of dt runs this many substeps of dt/n"},
    SettingField<AngularIntegrator>{"integrator", &WorldSettings::angularIntegrator, "", {}, Stored::Always,
                                    {0, 3}, "how angular velocity answers torque and the gyroscopic term"},
    SettingField<RotationUpdate>{"rotation_update", &WorldSettings::rotationUpdate, "", {}, Stored::Always, {},
                                 "how orientation follows angular velocity (tutorial and implicit_gyroscopic)"},
    SettingField<DampingModel>{"damping_model", &WorldSettings::dampingModel, "", {}, Stored::Always, {},
                               "how the bodies' damping rates turn into a velocity factor per step"},
    SettingField<std::optional<SplittingAxes>>{"splitting_axes", &WorldSettings::splittingAxes, "", {},
                                               Stored::WhenChanged, {},
                                               "axis order of the symplectic splitting; unset picks one per body"},
    SettingField<ContactSolver>{"solver", &WorldSettings::contactSolver, "", {}, Stored::Always, {0, 1},
                                "how contacts are resolved"},
    SettingField<int>{"iterations", &WorldSettings::iterations, "", Range::between(1, 1000), Stored::Always,
                      {1, 64}, "velocity iterations per substep"},
    SettingField<int>{"relax_iterations", &WorldSettings::relaxIterations, "", Range::between(0, 1000),
                      Stored::WhenChanged, {}, "soft step: iterations of the bias-free relax pass"},
    SettingField<double>{"contact_hertz", &WorldSettings::contactHertz, "Hz", Range::positive(),
                         Stored::WhenChanged, {}, "soft step: contact stiffness (at most 1/8 of the substep rate)"},
    SettingField<double>{"contact_damping_ratio", &WorldSettings::contactDampingRatio, "", Range::positive(),
                         Stored::WhenChanged, {}, "soft step: contact damping ratio"},
    SettingField<double>{"max_push_velocity", &WorldSettings::maxPushVelocity, "m/s", Range::positive(),
                         Stored::WhenChanged, {}, "the fastest that penetration is pushed out"},
    SettingField<double>{"baumgarte", &WorldSettings::baumgarte, "", Range::between(0.0, 1.0),
                         Stored::WhenChanged, {}, "sequential impulse: fraction of penetration fixed per step"},
    SettingField<double>{"linear_slop", &WorldSettings::linearSlop, "m", Range::nonNegative(), Stored::WhenChanged,
                         {}, "penetration left alone, so that resting contact is quiet"},
    SettingField<double>{"restitution_threshold", &WorldSettings::restitutionThreshold, "m/s",
                         Range::nonNegative(), Stored::WhenChanged, {}, "approach speed below which nothing bounces"},
    SettingField<bool>{"sleeping", &WorldSettings::sleeping, "", {}, Stored::Always, {},
                       "islands that stay at rest for sleep_time stop being simulated"},
    SettingField<double>{"sleep_linear_speed", &WorldSettings::sleepLinearSpeed, "m/s", Range::positive(),
                         Stored::WhenChanged, {}, "speed below which a body counts as resting"},
    SettingField<double>{"sleep_angular_speed", &WorldSettings::sleepAngularSpeed, "rad/s", Range::positive(),
                         Stored::WhenChanged, {}, "angular speed below which a body counts as resting"},
    SettingField<double>{"sleep_time", &WorldSettings::sleepTime, "s", Range::positive(), Stored::WhenChanged, {},
                         "how long a whole island must rest before it sleeps"},
    SettingField<int>{"threads", &WorldSettings::threads, "", Range::between(0, collision::kMaxThreads, "every core"),
                      Stored::Never, {}, "threads a step may use; the states are the same for any count"},
};

}  // namespace tumble
