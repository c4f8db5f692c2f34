#include "tumble/internal/validation.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "tumble/error.h"

namespace tumble::collision::detail {

void requireFinite(double value, std::string_view field) {
  if (!std::isfinite(value)) tumble::detail::throwField(field, value, "must be a finite number");
}

void requireFinite(const Vec3& value, std::string_view field) {
  if (!value.allFinite()) {
    tumble::detail::throwField(field, value.transpose(), "every component must be a finite number");
  }
}

namespace {

bool acceptablePosition(const Vec3& value) {
  return value.allFinite() && value.cwiseAbs().maxCoeff() <= kMaxCoordinate;
}

// 1e-6 accepts what an integrator's renormalised quaternions drift to, and nothing that is a
// different rotation.
bool acceptableUnitQuaternion(const Quat& q) {
  return q.coeffs().allFinite() && std::abs(q.norm() - 1.0) <= 1e-6;
}

}  // namespace

void requirePosition(const Vec3& value, std::string_view field) {
  requireFinite(value, field);
  if (value.cwiseAbs().maxCoeff() > kMaxCoordinate) {
    tumble::detail::throwField(field, value.transpose(),
                               "every coordinate must lie within 1e7 m of the origin");
  }
}

void requireNonNegative(double value, std::string_view field) {
  if (!std::isfinite(value) || value < 0.0) {
    tumble::detail::throwField(field, value, "must be a finite number, zero or more");
  }
}

void requirePositive(double value, std::string_view field) {
  if (!std::isfinite(value) || value <= 0.0) {
    tumble::detail::throwField(field, value, "must be a finite number greater than zero");
  }
}

void requireInRange(double value, double low, double high, std::string_view field) {
  if (!(value >= low && value <= high)) {
    std::ostringstream reason;
    reason << "must lie in [" << low << ", " << high << "]";
    tumble::detail::throwField(field, value, reason.str());
  }
}

void requireUnitQuaternion(const Quat& q, std::string_view field) {
  if (!acceptableUnitQuaternion(q)) {
    const double norm = q.norm();
    std::ostringstream value;
    value.precision(17);
    value << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "] (norm " << norm
          << ")";
    tumble::detail::throwField(field, value.str(), "must be a finite unit quaternion [w, x, y, z]");
  }
}

Pose checkedPose(const Pose& pose, std::string_view field) {
  // The fields' names only for the message: a body's pose is checked every step.
  if (!acceptablePosition(pose.position) || !acceptableUnitQuaternion(pose.orientation)) {
    const std::string prefix(field);
    requirePosition(pose.position, prefix + ".position");
    requireUnitQuaternion(pose.orientation, prefix + ".orientation");
  }
  return {pose.position, pose.orientation.normalized()};
}

namespace {

// The code point that starts at text[i], advancing i past it; empty for a byte that does not
// start a well-formed UTF-8 sequence (overlong forms, surrogates and values above U+10FFFF
// included), advancing i by that one byte.
std::optional<char32_t> decodeUtf8(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  char32_t code = 0;
  char32_t smallest = 0;
  if (lead < 0x80) {
    ++i;
    return lead;
  } else if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, code = lead & 0x1Fu, smallest = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, code = lead & 0x0Fu, smallest = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, code = lead & 0x07u, smallest = 0x10000;
  } else {
    ++i;
    return std::nullopt;
  }
  if (text.size() - i < length) {
    ++i;
    return std::nullopt;
  }
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned char next = byte(i + k);
    if ((next & 0xC0u) != 0x80u) {
      ++i;
      return std::nullopt;
    }
    code = (code << 6) | (next & 0x3Fu);
  }
  if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
    ++i;
    return std::nullopt;
  }
  i += length;
  return code;
}

bool isControl(char32_t code) { return code < 0x20 || (code >= 0x7F && code <= 0x9F); }

std::string hex(unsigned value, int digits) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%0*X", digits, value);
  return buffer;
}

}  // namespace

std::string textProblem(std::string_view text, std::size_t maxBytes) {
  if (text.size() > maxBytes) {
    return "must be at most " + std::to_string(maxBytes) + " bytes long, got " +
           std::to_string(text.size());
  }
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const std::optional<char32_t> code = decodeUtf8(text, i);
    if (!code) {
      return "must be valid UTF-8 (byte 0x" + hex(static_cast<unsigned char>(text[at]), 2) +
             " at byte offset " + std::to_string(at) + " is not)";
    }
    if (isControl(*code)) {
      return "must not contain control characters (U+" + hex(*code, 4) + " at byte offset " +
             std::to_string(at) + ")";
    }
  }
  return {};
}

void requireName(std::string_view name, std::string_view field) {
  const std::string problem = textProblem(name, kMaxNameBytes);
  if (!problem.empty()) tumble::detail::throwField(field, quotedForMessage(name), problem);
}

namespace {

std::string escaped(std::string_view text, bool quoting) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const std::optional<char32_t> code = decodeUtf8(text, i);
    if (!code) {
      out += "\\x" + hex(static_cast<unsigned char>(text[at]), 2);
    } else if (isControl(*code)) {
      out += "\\u" + hex(*code, 4);
    } else {
      if (quoting && (*code == '"' || *code == '\\')) out += '\\';
      out.append(text, at, i - at);
    }
  }
  return out;
}

}  // namespace

std::string printable(std::string_view text) { return escaped(text, false); }

std::string quotedForMessage(std::string_view text) {
  constexpr std::size_t kShown = 64;
  if (text.size() <= kShown) return '"' + escaped(text, true) + '"';
  std::size_t cut = kShown;
  // Cut before a character rather than through it (a sequence has at most 3 continuation bytes).
  for (int back = 0; back < 3 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u; ++back) {
    --cut;
  }
  return '"' + escaped(text.substr(0, cut), true) + "\"...";
}

std::string indexedField(std::string_view list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

void requireSortedPairs(std::span<const ContactPair> pairs, std::string_view list) {
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const ContactPair& p = pairs[i];
    const std::string ids = std::to_string(p.a) + ", " + std::to_string(p.b);
    if (p.a == 0 || !(p.a < p.b)) {
      tumble::detail::throwField(indexedField(list, i) + ".a, .b", ids, "must satisfy 0 < a < b");
    }
    if (i > 0 && !(std::pair(pairs[i - 1].a, pairs[i - 1].b) < std::pair(p.a, p.b))) {
      tumble::detail::throwField(indexedField(list, i) + ".a, .b", ids,
                                 "pairs must be sorted by (a, b), each once");
    }
  }
}

}  // namespace tumble::collision::detail
