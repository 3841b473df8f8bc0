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

}  // namespace quad::scenario_detail
