// A seeded, bounded fuzzer for the scene reader: the built-in scene files, broken in the ways a
// hand-edited or damaged file is (truncated, bytes flipped, keys deleted, types changed, numbers
// out of range, deep nesting). Every input must parse or throw tumble::Error; nothing may crash,
// leak or throw anything else. tests/fuzz holds a coverage-guided libFuzzer version.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/builtin_scenes.h"
#include "support/fuzz_checks.h"

namespace tumble::testing {
namespace {

using Json = nlohmann::json;

// Every input runs however slow the build is: a time cap would let a sanitizer build test less
// than the count this file promises.
constexpr int kInputs = 3000;

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class SceneMutator {
public:
  explicit SceneMutator(std::uint64_t seed) : random_(seed) {}

  std::string mutate(const std::string& original) {
    switch (below(8)) {
      case 0: return original.substr(0, below(original.size() + 1));
      case 1: return flipBytes(original);
      case 2: return replaceNumber(original);
      case 3: return splice(original);
      default: return mutateTree(original);
    }
  }

private:
  std::size_t below(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
  }

  std::string flipBytes(std::string text) {
    const std::size_t flips = 1 + below(8);
    for (std::size_t i = 0; i < flips && !text.empty(); ++i) {
      text[below(text.size())] = static_cast<char>(below(256));
    }
    return text;
  }

  // Numbers a parser or a solver can choke on, written as text so that even ones JSON cannot
  // hold (1e400, NaN) reach the reader.
  std::string replaceNumber(std::string text) {
    static const char* const kLiterals[] = {"1e308",
                                            "-1e308",
                                            "1e400",
                                            "-1e400",
                                            "1e-400",
                                            "5e-324",
                                            "NaN",
                                            "Infinity",
                                            "-0",
                                            "1.7976931348623157e308",
                                            "99999999999999999999999",
                                            "-9223372036854775809",
                                            "4294967297",
                                            "2147483648",
                                            "-2147483649",
                                            "0",
                                            "-1",
                                            "1e20",
                                            "0.5",
                                            "\"7\"",
                                            "null"};
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const bool digit = (text[i] >= '0' && text[i] <= '9') || text[i] == '-';
      if (digit && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '[' || text[i - 1] == ':' ||
                    text[i - 1] == ',')) {
        starts.push_back(i);
      }
    }
    if (starts.empty()) return text;
    const std::size_t count = 1 + below(3);
    for (std::size_t n = 0; n < count; ++n) {
      const std::size_t start = starts[below(starts.size())];
      if (start >= text.size()) continue;
      std::size_t end = start;
      while (end < text.size() &&
             std::string_view("0123456789+-.eE").find(text[end]) != std::string_view::npos)
        ++end;
      text.replace(start, end - start, kLiterals[below(std::size(kLiterals))]);
    }
    return text;
  }

  // A piece of the file pasted somewhere else in it.
  std::string splice(std::string text) {
    if (text.size() < 2) return text;
    const std::size_t from = below(text.size()),
                      length = below(std::min<std::size_t>(200, text.size() - from)) + 1;
    const std::string piece = text.substr(from, length);
    text.insert(below(text.size()), piece);
    return text;
  }

  Json replacementValue(const Json& old) {
    switch (below(12)) {
      case 0: return nullptr;
      case 1: return true;
      case 2: return "sphere";
      case 3: return Json::array();
      case 4: return Json::object();
      case 5: return 1e308;
      case 6: return -1e308;
      case 7: return 0;
      case 8: return -1;
      case 9: return std::numeric_limits<std::int64_t>::max();
      case 10: return Json::array({old, old});
      default: {
        Json deep = 1;
        const std::size_t depth = 1 + below(3000);
        for (std::size_t i = 0; i < depth; ++i) deep = Json::array({std::move(deep)});
        return deep;
      }
    }
  }

  // Structural edits: delete a key or an element, change a value's type, duplicate bodies.
  std::string mutateTree(const std::string& text) {
    Json root = Json::parse(text);
    const std::size_t edits = 1 + below(3);
    for (std::size_t e = 0; e < edits; ++e) {
      std::vector<Json*> nodes;
      collect(root, nodes);
      Json* node = nodes[below(nodes.size())];
      const std::size_t op = below(4);
      if (op == 0 && node->is_object() && !node->empty()) {
        auto it = node->begin();
        std::advance(it, static_cast<std::ptrdiff_t>(below(node->size())));
        node->erase(it.key());
      } else if (op == 1 && node->is_array() && !node->empty()) {
        node->erase(below(node->size()));
      } else if (op == 2 && node->is_object()) {
        (*node)["unexpected_key"] = replacementValue(*node);
      } else if (op == 3 && root.contains("bodies") && root["bodies"].is_array() &&
                 !root["bodies"].empty()) {
        Json& bodies = root["bodies"];
        const Json copy = bodies[below(bodies.size())];
        const std::size_t copies = 1 + below(40);
        for (std::size_t i = 0; i < copies; ++i) bodies.push_back(copy);
      } else {
        *node = replacementValue(*node);
      }
    }
    return root.dump();
  }

  static void collect(Json& node, std::vector<Json*>& out) {
    out.push_back(&node);
    if (node.is_structured() && out.size() < 4000) {
      for (Json& child : node) collect(child, out);
    }
  }

  std::mt19937_64 random_;
};

TEST(ModuleSceneFuzz, MutatedSceneFilesParseOrThrowSceneErrors) {
  std::vector<std::string> originals;
  for (const std::string& name : builtinSceneNames())
    originals.push_back(readFile(builtinSceneFile(name)));
  for (const std::string& text : originals)
    ASSERT_EQ(checkSceneText(text), "") << "an unmodified scene";

  SceneMutator mutator(7);
  int done = 0, failures = 0;
  for (; done < kInputs; ++done) {
    const std::string input =
        mutator.mutate(originals[static_cast<std::size_t>(done) % originals.size()]);
    const std::string problem = checkSceneText(input);
    if (!problem.empty() && ++failures <= 5) {
      ADD_FAILURE() << "input " << done << ": " << problem
                    << "\n  input starts: " << input.substr(0, 300);
    }
  }
  EXPECT_EQ(failures, 0);
  std::printf("scene fuzz: %d inputs\n", done);
}

}  // namespace
}  // namespace tumble::testing
