#pragma once
// The comma-separated lists tumble_bench and bench_smoke take (--engines a,b, --scenes a,b).

#include <sstream>
#include <string>
#include <vector>

namespace bench {

/// The non-empty items of `text` between commas, in order.
inline std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace bench
