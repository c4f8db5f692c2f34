#pragma once
// The values `tumble run` and tumble-viewer read from their command lines alike: numbers, read
// whole ("12abc", "1e3" for a count, "", "nan" and values out of range are refused). Refusals are
// a tumble::Error "FLAG = TEXT: WHY" that says what to type instead; command_options.h parses.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tumble::demos {

/// Throws tumble::Error "flag = value: why".
[[noreturn]] void badValue(std::string_view flag, std::string_view value, std::string_view why);

/// The whole number `text` spells, if it lies in [low, high]; otherwise throws naming `flag`.
std::int64_t wholeNumber(std::string_view flag, std::string_view text, std::int64_t low,
                         std::int64_t high);

/// The finite number `text` spells, all of it; empty for anything else ("", "1x", "nan", "inf").
std::optional<double> finiteNumber(std::string_view text);

}  // namespace tumble::demos
