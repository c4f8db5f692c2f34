// tumble: runs a scene headless and prints what happened.
//
//   tumble run SCENE [options]      tumble run --help lists them, a flag per world setting too
//   tumble list
//   tumble export-scenes DIR
//   tumble settings [--markdown]
//
// Exit status: 0 done, 1 the run failed part-way (a step the world refused, a CSV write error),
// 2 bad arguments, a bad scene file or an output file that cannot be written.
//
// Whatever came from a file or the command line is printed through printable(), so a name
// holding an escape sequence shows as text instead of acting on the terminal.

#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "command_options.h"
#include "run_command.h"
#include "run_options.h"
#include "scene_catalog.h"
#include "settings_table.h"
#include "terminal_text.h"

namespace {

using tumble::demos::CommandOptions;
using tumble::demos::printable;

int listScenes(CommandOptions&) {
  for (const tumble::catalog::SceneEntry& entry : tumble::catalog::scenes())
    std::printf("%-14s %s\n", entry.name.c_str(), entry.description.c_str());
  return 0;
}

void describeExport(CommandOptions& command) {
  command.positional("DIR", "the folder to write NAME.json into, e.g. demos/scenes", true);
}

int exportScenes(CommandOptions& command) {
  if (!command.positionalWord() || command.positionalWord()->empty())
    throw tumble::Error("export-scenes: takes one folder, e.g. tumble export-scenes demos/scenes");
  for (const std::string& file : tumble::catalog::exportScenes(*command.positionalWord()))
    std::printf("wrote %s\n", printable(file).c_str());
  return 0;
}

void describeSettings(CommandOptions& command) {
  command.toggle("--markdown", "print the table as Markdown, as docs/api.md holds it");
}

int printSettings(CommandOptions& command) {
  const std::string table = command.value("--markdown") ? tumble::demos::settingsMarkdown()
                                                        : tumble::demos::settingsText();
  std::fputs(table.c_str(), stdout);
  return 0;
}

int runScene(CommandOptions& command) {
  return tumble::demos::runScene(tumble::demos::readRunOptions(command));
}

// A command is one entry here: its name, what --help says of it, its options and what it does.
struct Command {
  std::string_view name;
  std::string_view summary;
  void (*describe)(CommandOptions&);
  int (*run)(CommandOptions&);
};

constexpr Command kCommands[] = {
    {"run", "runs a scene headless and prints what happened", tumble::demos::describeRunOptions,
     runScene},
    {"list", "lists the built-in scenes", nullptr, listScenes},
    {"export-scenes", "writes every built-in scene to DIR/NAME.json", describeExport, exportScenes},
    {"settings", "lists the world settings: key, unit, range, default, meaning", describeSettings,
     printSettings},
};

std::string commandName(const Command& command) { return "tumble " + std::string(command.name); }

std::string usage() {
  std::string text;
  for (const Command& entry : kCommands) {
    CommandOptions command(commandName(entry), std::string(entry.summary));
    if (entry.describe) entry.describe(command);
    const std::string line = command.usage();
    text += text.empty() ? line : "       " + line.substr(std::string_view("usage: ").size());
    text += "\n";
  }
  text += "SCENE is a built-in scene's name (see tumble list) or a path to a .json scene file.\n"
          "commands:\n";
  for (const Command& entry : kCommands) {
    text += "  " + std::string(entry.name) + std::string(15 - entry.name.size(), ' ') +
            std::string(entry.summary) + "\n";
  }
  text += "tumble COMMAND --help lists the options of a command.\n";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || (args[0] == "run" && args.size() == 1)) {
      std::fputs(usage().c_str(), stderr);
      return 2;
    }
    if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      std::fputs(usage().c_str(), stdout);
      return 0;
    }
    for (const Command& entry : kCommands) {
      if (args[0] != entry.name) continue;
      CommandOptions command(commandName(entry), std::string(entry.summary));
      if (entry.describe) entry.describe(command);
      if (!command.parse(std::vector<std::string>(args.begin() + 1, args.end()))) {
        std::fputs(command.help().c_str(), stdout);
        return 0;
      }
      return entry.run(command);
    }
    std::fprintf(stderr, "tumble: %s: unknown command\n%s", printable(args[0]).c_str(),
                 usage().c_str());
    return 2;
  } catch (const tumble::Error& e) {
    std::fprintf(stderr, "tumble: %s\n", printable(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumble: %s\n", printable(e.what()).c_str());
    return 1;
  }
}
