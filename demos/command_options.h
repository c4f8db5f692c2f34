#pragma once
// One command's options, parsed by CLI11, with the wording every command of the project uses for
// what goes wrong: an unknown option is called unknown (with the list), a missing value or
// another option in its place is called missing, and a second use of an option that is not
// repeatable is refused with both values. Every refusal is a tumble::Error "FLAG...: WHY".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace tumble::demos {

class CommandOptions {
public:
  CommandOptions(const CommandOptions&) = delete;  // CLI11 holds pointers into it
  CommandOptions& operator=(const CommandOptions&) = delete;
  /// `command` names the command in messages and usage ("tumble run"); `summary` heads --help.
  CommandOptions(std::string command, std::string summary);

  /// Takes one positional word, named `name` in usage ("SCENE"); a second one is refused, and so
  /// is none when `required`.
  void positional(std::string name, std::string help, bool required);
  /// `--flag VALUE`: `value` names the value in messages and usage ("N", "FILE").
  void option(std::string flag, std::string value, std::string help, bool repeatable = false);
  /// `--flag`, which takes no value.
  void toggle(std::string flag, std::string help);

  /// Parses `args` (the words after the command's name). Throws tumble::Error as described
  /// above; false when --help was asked for, which `help()` then answers.
  bool parse(const std::vector<std::string>& args);

  /// The positional word, if one was given.
  const std::optional<std::string>& positionalWord() const { return positionalWord_; }
  /// The value given to `flag`, if it was given (empty for a toggle).
  std::optional<std::string> value(std::string_view flag) const;
  /// Every value given to a repeatable `flag`, in order.
  std::vector<std::string> values(std::string_view flag) const;

  /// "--steps N, --seconds T, ...": the options, for messages.
  std::string list() const;
  /// The generated --help text: usage, then one line per option.
  std::string help();
  /// The usage line alone: "usage: tumble run SCENE [options]"; help() lists the options.
  std::string usage() const;

private:
  struct Entry {
    std::string flag, value;
    bool repeatable = false;
    CLI::Option* option = nullptr;  // CLI11's, which holds the words given
  };
  const Entry* find(std::string_view flag) const;
  void checkWords(const std::vector<std::string>& args) const;

  std::string command_;
  CLI::App app_;
  std::string positionalName_;
  bool positionalRequired_ = false;
  std::string positionalText_;
  CLI::Option* positionalOption_ = nullptr;
  std::optional<std::string> positionalWord_;
  std::vector<Entry> entries_;
};

}  // namespace tumble::demos
