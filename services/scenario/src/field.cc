#include "field.h"

#include <map>

namespace quad::scenario_detail {

std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& root) {
  if (root.IsSequence()) {
    for (const auto& item : root)
      if (auto d = find_duplicate_key(item)) return d;
    return std::nullopt;
  }
  if (!root.IsMap()) return std::nullopt;
  std::map<std::string, int> seen;  // key -> its 1-based line
  for (const auto& kv : root) {
    if (kv.first.IsScalar()) {
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = seen.emplace(kv.first.Scalar(), line);
      if (!fresh)
        return DuplicateKey{line, "key '" + kv.first.Scalar() + "' given twice (lines " +
                                      std::to_string(it->second) + " and " + std::to_string(line) +
                                      ")"};
    }
    if (auto d = find_duplicate_key(kv.second)) return d;
  }
  return std::nullopt;
}

namespace {

// Counts the nodes under `n` (aliases expanded) into `count`; the first node past a bound.
std::optional<DuplicateKey> walk(const YAML::Node& n, int depth, std::size_t& count) {
  if (++count > kMaxNodes)
    return DuplicateKey{n.Mark().line + 1, "the document expands to more than " +
                                               std::to_string(kMaxNodes) +
                                               " nodes (nested aliases?): refused"};
  if (depth > kMaxDepth)
    return DuplicateKey{n.Mark().line + 1,
                        "nested deeper than " + std::to_string(kMaxDepth) + " levels: refused"};
  if (n.IsSequence()) {
    for (const auto& item : n)
      if (auto d = walk(item, depth + 1, count)) return d;
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      if (auto d = walk(kv.first, depth + 1, count)) return d;
      if (auto d = walk(kv.second, depth + 1, count)) return d;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<DuplicateKey> exceeds_bounds(const YAML::Node& root) {
  std::size_t count = 0;
  return walk(root, 0, count);
}

}  // namespace quad::scenario_detail
