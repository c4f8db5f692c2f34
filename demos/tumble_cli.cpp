// tumble: runs a scene headless and prints what happened.
//
//   tumble run SCENE [--steps N | --seconds T] [--csv FILE] [--every K] [--dt DT]
//                    [--integrator NAME] [--solver NAME] [--substeps N] [--iterations N]
//                    [--threads N]
//   tumble list
//   tumble export-scenes DIR
//
// Exit status: 0 done, 1 the run failed part-way (a step the world refused, a CSV write error),
// 2 bad arguments, a bad scene file or an output file that cannot be written.
//
// Whatever came from a file or the command line is printed through printable(), so a name
// holding an escape sequence shows as text instead of acting on the terminal.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "run_command.h"
#include "run_options.h"
#include "scene_catalog.h"
#include "terminal_text.h"

namespace {

using tumble::demos::printable;

constexpr const char* kUsage =
    "usage: tumble run SCENE [--steps N | --seconds T] [--csv FILE] [--every K] [--dt DT]\n"
    "                  [--integrator NAME] [--solver NAME] [--substeps N] [--iterations N]\n"
    "                  [--threads N] [--png FILE]\n"
    "       tumble list\n"
    "       tumble export-scenes DIR   (writes every built-in scene to DIR/NAME.json)\n"
    "SCENE is a built-in scene's name (see tumble list) or a path to a .json scene file.\n"
    "integrators: tutorial, implicit_gyroscopic, symplectic2, symplectic4\n"
    "solvers: sequential_impulse, soft_step\n";

int listScenes() {
  for (const tumble::catalog::SceneEntry& entry : tumble::catalog::scenes())
    std::printf("%-14s %s\n", entry.name.c_str(), entry.description.c_str());
  return 0;
}

int exportScenes(const std::vector<std::string>& args) {
  if (args.size() != 2) {
    std::fprintf(stderr, "tumble: export-scenes: takes one folder, e.g. tumble export-scenes demos/scenes\n");
    return 2;
  }
  for (const std::string& file : tumble::catalog::exportScenes(args[1]))
    std::printf("wrote %s\n", printable(file).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || (args[0] == "run" && args.size() == 1)) {
      std::fputs(kUsage, stderr);
      return 2;
    }
    if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (args[0] == "list") {
      if (args.size() > 1) {
        std::fprintf(stderr, "tumble: list: takes no arguments, got %s\n", printable(args[1]).c_str());
        return 2;
      }
      return listScenes();
    }
    if (args[0] == "export-scenes") return exportScenes(args);
    if (args[0] == "run") {
      const std::vector<std::string> rest(args.begin() + 1, args.end());
      return tumble::demos::runScene(tumble::demos::parseRunOptions(rest));
    }
    std::fprintf(stderr, "tumble: %s: unknown command\n%s", printable(args[0]).c_str(), kUsage);
    return 2;
  } catch (const tumble::Error& e) {
    std::fprintf(stderr, "tumble: %s\n", printable(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumble: %s\n", printable(e.what()).c_str());
    return 1;
  }
}
