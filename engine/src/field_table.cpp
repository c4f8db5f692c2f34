#include "tumble/field_table.h"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace tumble {
namespace {

// As the checks have always printed bounds: six significant digits, so 1 reads "1".
std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string whole(double value) { return std::to_string(static_cast<std::int64_t>(value)); }

std::string lowEnd(const Range& range) {
  std::string text = whole(range.low);
  if (!range.lowMeaning.empty()) text += " (" + std::string(range.lowMeaning) + ")";
  return text;
}

}  // namespace

std::string rangeRequirement(const Range& range, bool wholeNumber) {
  if (wholeNumber)
    return "must be a whole number from " + lowEnd(range) + " to " + whole(range.high);
  const bool low = std::isfinite(range.low), high = std::isfinite(range.high);
  if (!low && !high) return "must be a finite number";
  if (low && !high && range.low == 0.0) {
    return range.lowOpen ? "must be a finite number greater than zero"
                         : "must be a finite number, zero or more";
  }
  if (low && high && !range.lowOpen && !range.highOpen) {
    return "must lie in [" + number(range.low) + ", " + number(range.high) + "]";
  }
  std::string text = "must be a finite number";
  if (low) text += (range.lowOpen ? " greater than " : " at least ") + number(range.low);
  if (low && high) text += " and";
  if (high) text += (range.highOpen ? " less than " : " at most ") + number(range.high);
  return text;
}

std::string rangeSummary(const Range& range, bool wholeNumber) {
  if (wholeNumber) return lowEnd(range) + " to " + whole(range.high);
  const bool low = std::isfinite(range.low), high = std::isfinite(range.high);
  if (!low && !high) return "any";
  if (!high) return (range.lowOpen ? "> " : ">= ") + number(range.low);
  if (!low) return (range.highOpen ? "< " : "<= ") + number(range.high);
  return (range.lowOpen ? "(" : "[") + number(range.low) + ", " + number(range.high) +
         (range.highOpen ? ")" : "]");
}

}  // namespace tumble
