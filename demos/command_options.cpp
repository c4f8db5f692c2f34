#include "command_options.h"

#include <algorithm>
#include <cctype>
#include <memory>
#include <utility>

#include "tumble/error.h"

namespace tumble::demos {
namespace {

// CLI11's layout for the option lines, with the project's usage line in place of its own.
class UsageFormatter : public CLI::Formatter {
public:
  explicit UsageFormatter(std::string usage) : usage_(std::move(usage)) {}
  std::string make_usage(const CLI::App*, std::string) const override { return usage_ + "\n"; }

private:
  std::string usage_;
};

bool isOption(const std::string& word) { return word.size() > 1 && word[0] == '-'; }

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace

CommandOptions::CommandOptions(std::string command, std::string summary)
    : command_(std::move(command)), app_(std::move(summary), command_) {
  app_.allow_extras();  // reported by checkWords, in the project's words
  app_.set_help_flag("--help,-h", "print this help and exit");
}

void CommandOptions::positional(std::string name, std::string help, bool required) {
  positionalName_ = std::move(name);
  positionalRequired_ = required;
  positionalOption_ = app_.add_option(positionalName_, positionalText_, std::move(help));
}

void CommandOptions::option(std::string flag, std::string value, std::string help,
                            bool repeatable) {
  Entry& entry =
      entries_.emplace_back(Entry{std::move(flag), std::move(value), repeatable, nullptr});
  // Zero or one word each time, so that a missing value is ours to name, not CLI11's.
  entry.option = app_.add_option(entry.flag)
                     ->description(std::move(help))
                     ->expected(0, 1)
                     ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
                     ->type_name(entry.value);
}

void CommandOptions::toggle(std::string flag, std::string help) {
  Entry& entry = entries_.emplace_back(Entry{std::move(flag), "", false, nullptr});
  entry.option = app_.add_flag(entry.flag)->description(std::move(help));
}

bool CommandOptions::parse(const std::vector<std::string>& args) {
  app_.formatter(std::make_shared<UsageFormatter>(usage()));
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app_.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return false;
  } catch (const CLI::ParseError& e) {
    throw Error(command_ + ": " + e.what());
  }
  checkWords(args);
  if (positionalOption_ && positionalOption_->count() > 0) positionalWord_ = positionalText_;
  return true;
}

void CommandOptions::checkWords(const std::vector<std::string>& args) const {
  for (const std::string& word : app_.remaining()) {
    if (isOption(word)) {
      throw Error(word + ": unknown option; " + command_ + " takes " +
                  (entries_.empty() ? std::string("none") : list()));
    }
    if (positionalName_.empty()) {
      throw Error(command_.substr(command_.rfind(' ') + 1) + ": takes no arguments, got " + word);
    }
    const std::string what = lowercase(positionalName_);
    throw Error(what + " = " + word + ": give only one " + what + " (already have " +
                positionalText_ + ")");
  }
  for (const Entry& entry : entries_) {
    const std::size_t uses = entry.option->count();
    const std::vector<std::string>& texts = entry.option->results();
    // Found in the words themselves: CLI11 records a missing value differently depending on
    // whether the option came before. An option where the value should be means the value was
    // left out, not that it is "--dt".
    for (std::size_t i = 0; i < args.size() && !entry.value.empty(); ++i) {
      if (args[i] != entry.flag) continue;
      if (i + 1 == args.size()) throw Error(entry.flag + ": needs a value");
      if (args[i + 1].rfind("--", 0) == 0) {
        throw Error(entry.flag + ": needs a value (got the option " + args[i + 1] + " instead)");
      }
    }
    if (uses > 1 && !entry.repeatable) {
      throw Error(
          entry.flag + ": given twice" +
          (entry.value.empty() ? std::string() : " (" + texts[0] + ", then " + texts[1] + ")") +
          "; give it once");
    }
  }
}

const CommandOptions::Entry* CommandOptions::find(std::string_view flag) const {
  for (const Entry& entry : entries_) {
    if (entry.flag == flag) return &entry;
  }
  return nullptr;
}

std::optional<std::string> CommandOptions::value(std::string_view flag) const {
  const Entry* entry = find(flag);
  if (!entry || entry->option->count() == 0) return std::nullopt;
  const std::vector<std::string>& texts = entry->option->results();
  return texts.empty() ? std::string() : texts.front();
}

std::vector<std::string> CommandOptions::values(std::string_view flag) const {
  const Entry* entry = find(flag);
  return entry ? entry->option->results() : std::vector<std::string>{};
}

std::string CommandOptions::list() const {
  std::string text;
  for (const Entry& entry : entries_) {
    if (!text.empty()) text += ", ";
    text += entry.flag;
    if (!entry.value.empty()) text += " " + entry.value;
  }
  return text;
}

std::string CommandOptions::usage() const {
  std::string out = "usage: " + command_;
  if (!positionalName_.empty())
    out += " " + (positionalRequired_ ? positionalName_ : "[" + positionalName_ + "]");
  if (!entries_.empty()) out += " [options]";
  return out;
}

std::string CommandOptions::help() {
  app_.formatter(std::make_shared<UsageFormatter>(usage()));
  return app_.help();
}

}  // namespace tumble::demos
