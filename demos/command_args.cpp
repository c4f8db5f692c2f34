#include "command_args.h"

#include <algorithm>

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
  if (text.empty() || error != std::errc() || stop != end) badValue(flag, text, "not a whole number");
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

OptionReader::OptionReader(std::string_view command, std::span<const OptionSpec> specs)
    : command_(command), specs_(specs) {}

std::string OptionReader::list() const {
  std::string text;
  for (const OptionSpec& spec : specs_) {
    if (!text.empty()) text += ", ";
    text += spec.name;
    if (!spec.value.empty()) text += " " + std::string(spec.value);
  }
  return text;
}

std::string OptionReader::read(const std::vector<std::string>& args, std::size_t& i) {
  const std::string& arg = args[i];
  const auto spec = std::find_if(specs_.begin(), specs_.end(),
                                 [&](const OptionSpec& s) { return s.name == arg; });
  if (spec == specs_.end()) throw Error(arg + ": unknown option; " + command_ + " takes " + list());
  std::string value;
  if (!spec->value.empty()) {
    // An option where the value should be means the value was left out, not that it is "--dt".
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
      throw Error(arg + ": needs a value" +
                  (i + 1 < args.size() ? " (got the option " + args[i + 1] + " instead)" : ""));
    }
    value = args[++i];
  }
  if (const auto [earlier, fresh] = given_.emplace(arg, value); !fresh && !spec->repeatable) {
    throw Error(arg + ": given twice" +
                (spec->value.empty() ? std::string() : " (" + earlier->second + ", then " + value + ")") +
                "; give it once");
  }
  return value;
}

bool takeScene(const std::string& arg, std::string& scene, bool& haveScene) {
  if (arg.rfind("--", 0) == 0) return false;
  if (haveScene) throw Error("scene = " + arg + ": give only one scene (already have " + scene + ")");
  scene = arg;
  haveScene = true;
  return true;
}

}  // namespace tumble::demos
