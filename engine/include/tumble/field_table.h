#pragma once
// One description per field of a settings record: its key, unit, accepted range, meaning and
// member. Validation, the scene reader and writer, snapshots, the command line, the viewer's
// panel and the settings table in docs/api.md all read the same table, so a field is written
// out once. The record's own member initialisers are the defaults.

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

namespace tumble {

/// The numbers a field accepts: from `low` to `high`, each end open or closed. An infinite end
/// bounds nothing, and a real-valued field must be finite whatever its range.
struct Range {
  double low = -std::numeric_limits<double>::infinity();  ///< the smallest value, or its bound
  double high = std::numeric_limits<double>::infinity();  ///< the largest value, or its bound
  bool lowOpen = false;                                   ///< `low` itself is refused
  bool highOpen = false;                                  ///< `high` itself is refused
  std::string_view lowMeaning{};  ///< what `low` stands for, said in messages ("every core")

  /// Any finite number.
  static constexpr Range finite() { return {}; }
  /// Greater than zero.
  static constexpr Range positive() { return {.low = 0.0, .lowOpen = true}; }
  /// Zero or more.
  static constexpr Range nonNegative() { return {.low = 0.0}; }
  /// From `low` to `high`, both included; `lowMeaning` says what `low` stands for.
  static constexpr Range between(double low, double high, std::string_view lowMeaning = {}) {
    return {.low = low, .high = high, .lowMeaning = lowMeaning};
  }

  /// Whether `value` lies in the range; NaN never does.
  constexpr bool contains(double value) const {
    const bool aboveLow = lowOpen ? value > low : value >= low;
    const bool belowHigh = highOpen ? value < high : value <= high;
    return aboveLow && belowHigh;
  }
};

/// Where a field is kept besides the record itself.
enum class Stored {
  Always,       ///< in snapshots, and written to every scene file
  WhenChanged,  ///< in snapshots, and written to a scene file when it differs from the default
  Never,        ///< how a process runs the record, not part of it: neither scenes nor snapshots
};

/// The span a viewer's slider covers: a narrower, everyday part of the accepted range.
struct SliderSpan {
  double low = 0.0;          ///< the slider's left end
  double high = 0.0;         ///< the slider's right end
  bool logarithmic = false;  ///< spread the span by ratio rather than by difference
};

/// One field of `Record`, of type `Value` (a number, a flag, a vector or a named enum).
template <typename Record, typename Value>
struct Field {
  using RecordType = Record;  ///< the record the field belongs to
  using ValueType = Value;    ///< the field's type

  /// the name in scene files, messages and docs; `--key-with-dashes` on the command line
  std::string_view key;
  Value Record::*member;     ///< where the value lives
  std::string_view unit;     ///< SI unit ("m/s", "Hz"); empty for counts, names and pure numbers
  Range range;               ///< the accepted values of a number; ignored for other types
  Stored stored;             ///< whether scene files and snapshots keep it
  SliderSpan slider;         ///< the viewer's slider; for a name any non-empty span shows its list
  std::string_view meaning;  ///< one line for docs and --help

  /// The value in `record`.
  constexpr const Value& of(const Record& record) const { return record.*member; }
  /// The value in `record`, to change.
  constexpr Value& of(Record& record) const { return record.*member; }
  /// Whether the viewer shows this field.
  constexpr bool inPanel() const { return slider.low < slider.high; }
};

/// Calls `visit(field)` for each field of `table` (a tuple of Fields), in table order.
template <typename Table, typename Visit>
constexpr void forEachField(const Table& table, Visit&& visit) {
  std::apply([&](const auto&... field) { (visit(field), ...); }, table);
}

/// How a message says which values `range` accepts: "must be a finite number greater than zero",
/// "must lie in [0, 1]", "must be a whole number from 1 to 1000" (`whole` for integer fields).
std::string rangeRequirement(const Range& range, bool whole);

/// The range as a docs table shows it: "> 0", ">= 0", "[0, 1]", "1 to 1000", "any".
std::string rangeSummary(const Range& range, bool whole);

}  // namespace tumble
