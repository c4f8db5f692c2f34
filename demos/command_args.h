#pragma once
// What `tumble run` and tumble-viewer read from their command lines alike: numbers, read whole
// ("12abc", "1e3" for a count, "", "nan" and values out of range are refused), and the one
// positional scene. Refusals are a tumble::Error "FLAG = TEXT: WHY" that says what to type instead.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tumble::demos {

/// Throws tumble::Error "flag = value: why".
[[noreturn]] void badValue(std::string_view flag, std::string_view value, std::string_view why);

/// The whole number `text` spells, if it lies in [low, high]; otherwise throws naming `flag`.
std::int64_t wholeNumber(std::string_view flag, std::string_view text, std::int64_t low,
                         std::int64_t high);

/// The finite number `text` spells, all of it; empty for anything else ("", "1x", "nan", "inf").
std::optional<double> finiteNumber(std::string_view text);

/// One option a command takes. `value` names its value in messages ("N", "FILE"); empty for a
/// switch, which takes none. Only a repeatable option may be given more than once.
struct OptionSpec {
  std::string_view name;
  std::string_view value;
  bool repeatable = false;
};

/// Reads options against one command's list, the same way for every command: an unknown option
/// is called unknown (with the list), a missing value or another option in its place is called
/// missing, and a second use of an option that is not repeatable is refused with both values.
class OptionReader {
public:
  /// `command` names the program in messages ("tumble run"); `specs` must outlive the reader.
  OptionReader(std::string_view command, std::span<const OptionSpec> specs);
  /// The value of the option at args[i] (empty for a switch); i moves to the last word used.
  /// Throws tumble::Error as described above.
  std::string read(const std::vector<std::string>& args, std::size_t& i);
  /// "--steps N, --seconds T, ...": the options, for messages and usage.
  std::string list() const;

private:
  std::string command_;
  std::span<const OptionSpec> specs_;
  std::map<std::string, std::string, std::less<>> given_;  // option -> its value
};

/// Whether `arg` is positional (no leading "--"); if so it becomes `scene`, and a second one
/// throws, since a run shows one scene. `haveScene` tracks whether one was given.
bool takeScene(const std::string& arg, std::string& scene, bool& haveScene);

}  // namespace tumble::demos
