#pragma once
// Argument checks shared by the public entry points of both libraries, so that the engine and the
// collision module word a bad value the same way. Each throws tumble::Error "field = value:
// reason". Internal: on the include path of Tumble's own sources only, never installed.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "tumble/collision/collision_state.h"
#include "tumble/math.h"

namespace tumble::collision::detail {

/// A finite number.
void requireFinite(double value, std::string_view field);
/// Three finite components.
void requireFinite(const Vec3& value, std::string_view field);
/// A finite position within kMaxCoordinate (m) of the origin on every axis.
void requirePosition(const Vec3& value, std::string_view field);
/// A finite number, zero or more.
void requireNonNegative(double value, std::string_view field);
/// A finite number greater than zero.
void requirePositive(double value, std::string_view field);
/// A number in [low, high]; NaN never is.
void requireInRange(double value, double low, double high, std::string_view field);
/// A finite quaternion within 1e-6 of unit norm: further off is a mistake, not round-off.
void requireUnitQuaternion(const Quat& q, std::string_view field);

/// A pose whose position passes requirePosition and whose orientation passes
/// requireUnitQuaternion (fields `field.position`, `field.orientation`); returns it with the
/// orientation renormalised.
Pose checkedPose(const Pose& pose, std::string_view field);

/// The longest name a body or a scene may have, in bytes of UTF-8: room for any label a person
/// would type, and short enough that a message quoting it stays one line.
inline constexpr std::size_t kMaxNameBytes = 256;

/// Why `text` cannot be shown as a name or a line of text, or empty when it can: it must be valid
/// UTF-8, hold no control character (C0, DEL or C1, which a terminal would obey rather than
/// print) and be at most `maxBytes` long. The reason names the first offending byte.
std::string textProblem(std::string_view text, std::size_t maxBytes);
/// A name (at most kMaxNameBytes) that textProblem accepts; else throws
/// `field = "QUOTED": reason`, the name quoted by quotedForMessage.
void requireName(std::string_view name, std::string_view field);

/// `text` with every control character and every byte that is not UTF-8 written as an escape
/// (`\u001B`, `\xFF`), so that echoing untrusted text in a message can never drive a terminal.
std::string printable(std::string_view text);
/// printable(text) between double quotes, with `"` and `\` escaped, cut to its first 64 bytes
/// (then `...`) so that a long value cannot swamp the message.
std::string quotedForMessage(std::string_view text);

/// "list[i]": the name of a list's element in a message.
std::string indexedField(std::string_view list, std::size_t i);
/// Each pair with 0 < a < b, and the list sorted by (a, b), each pair once. Such lists may name
/// colliders removed since (a candidate pair, an end event), so only their order is checked.
void requireSortedPairs(std::span<const ContactPair> pairs, std::string_view list);

}  // namespace tumble::collision::detail
