#include "command_args.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "tumble/error.h"

namespace tumble::demos {

void badValue(std::string_view flag, std::string_view value, std::string_view why) {
  throw Error(std::string(flag) + " = " + std::string(value) + ": " + std::string(why));
}

std::int64_t wholeNumber(std::string_view flag, std::string_view text, std::int64_t low,
                         std::int64_t high) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end)
    badValue(flag, text, "not a whole number");
  if (value < low || value > high) {
    badValue(flag, text, "must be from " + std::to_string(low) + " to " + std::to_string(high));
  }
  return value;
}

std::optional<double> finiteNumber(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace tumble::demos
