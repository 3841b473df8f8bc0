// A YAML node with the key path that led to it, for messages naming file, line and key
// (the scenario loader's internals, shared by its files).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "quad/scenario/scenario_loader.h"

namespace quad::scenario_detail {

// The first mapping anywhere in `root` that gives one key twice (yaml-cpp keeps both and
// reads the first): the second one's line (1-based) and a message naming both lines.
struct DuplicateKey {
  int line;
  std::string message;
};
std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& root);

// The bounds of a document as its readers see it, aliases expanded: yaml-cpp shares an
// aliased node, but every walk over the document visits it once per reference, so a few lines
// of nested aliases cost exponential time (a "billion laughs" file took 105 s to refuse).
// A scenario of 512 vehicles has about 40 000 nodes.
constexpr std::size_t kMaxNodes = 1'000'000;
constexpr int kMaxDepth = 64;
// The first bound `root` exceeds: its 1-based line and a message; none when within both.
std::optional<DuplicateKey> exceeds_bounds(const YAML::Node& root);

// A YAML node with the key path that led to it, for messages; optionally laid over a mapping
// of defaults (a vehicle over vehicle_defaults): a key the node lacks is read from the
// defaults, mappings present in both are overlaid key by key, anything else is the node's.
// Nothing is copied or merged (merging yaml-cpp nodes of one document costs time in the size
// of the document, for each vehicle).
class Field {
 public:
  // `fallback_line` (0-based) is reported for nodes that have no position of their own.
  Field(const YAML::Node& node, std::string path, const std::string* origin, int fallback_line = -1,
        const YAML::Node& defaults = YAML::Node())
      : node_(node),
        defaults_(defaults),
        path_(std::move(path)),
        origin_(origin),
        line_(fallback_line) {
    if (node_ && node_.Mark().line >= 0) line_ = node_.Mark().line;
  }

  Field(const Field&) = default;
  // Not assignable: yaml-cpp's Node::operator= writes the other node into the document.
  Field& operator=(const Field&) = delete;

  int line() const { return line_; }

  [[noreturn]] void fail(const std::string& reason) const {
    std::ostringstream msg;
    msg << *origin_;
    if (line_ >= 0) msg << ":" << line_ + 1;
    msg << ": " << (path_.empty() ? "(top level)" : path_) << ": " << reason;
    throw ScenarioError(msg.str());
  }

  bool has(const std::string& key) const { return own(key) || inherited(key); }

  Field operator[](const std::string& key) const {
    if (!has(key)) fail("missing required key '" + key + "'");
    return child(key);
  }

  Field child(const std::string& key) const {
    const std::string path = path_.empty() ? key : path_ + "." + key;
    if (!own(key)) return Field(defaults()[key], path, origin_, line_);
    const YAML::Node mine = node()[key];
    const YAML::Node base = inherited(key) ? defaults()[key] : YAML::Node();
    // A trajectory or attitude law of another type replaces the default one whole.
    const bool typed = key == "trajectory" || key == "attitude_law";
    const bool other_type = typed && base.IsMap() && mine.IsMap() && base["type"] && mine["type"] &&
                            base["type"].Scalar() != mine["type"].Scalar();
    const bool overlay = base.IsMap() && mine.IsMap() && !other_type;
    return Field(mine, path, origin_, line_, overlay ? base : YAML::Node());
  }

  Field at(std::size_t i) const {
    return Field(node_[i], path_ + "[" + std::to_string(i) + "]", origin_, line_);
  }

  std::size_t size() const { return node_.size(); }

  // The keys of a mapping: its own and those it inherits from the defaults, each once.
  std::set<std::string> keys() const {
    std::set<std::string> out;
    for (const YAML::Node* map : {&node_, &defaults_})
      if (map->IsMap())
        for (const auto& kv : *map) out.insert(kv.first.as<std::string>());
    return out;
  }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }

  void require_map(const std::set<std::string>& allowed) const {
    if (!node_.IsMap()) fail("must be a mapping");
    for (const YAML::Node* map : {&node_, &defaults_}) {
      if (!map->IsMap()) continue;
      for (const auto& kv : *map) {
        const std::string key = kv.first.as<std::string>();
        if (!allowed.count(key)) {
          std::string list;
          for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
          Field(kv.first, path_.empty() ? key : path_ + "." + key, origin_, line_)
              .fail("unknown key (allowed: " + list + ")");
        }
      }
    }
  }

  double number() const {
    if (!node_.IsScalar()) fail("must be a number");
    double x;
    try {
      x = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("must be a number, got '" + node_.Scalar() + "'");
    }
    if (!std::isfinite(x)) fail("must be a finite number");
    return x;
  }

  double positive() const {
    const double x = number();
    if (!(x > 0.0)) fail("must be > 0");
    return x;
  }

  std::string text() const {
    if (!node_.IsScalar()) fail("must be a string");
    return node_.Scalar();
  }

  int integer() const {
    const double x = number();
    if (x != std::floor(x) || x < 0 || x > 1e9) fail("must be a whole number in [0, 1e9]");
    return static_cast<int>(x);
  }

  Vec3 vec3() const {
    if (!node_.IsSequence() || node_.size() != 3) fail("must be a list of 3 numbers");
    return {at(0).number(), at(1).number(), at(2).number()};
  }

  // A gain: 3 numbers (the diagonal) or 3 rows of 3; must be symmetric positive definite.
  Mat3 gain() const {
    if (!node_.IsSequence() || node_.size() != 3)
      fail("must be 3 numbers (a diagonal) or 3 rows of 3 numbers");
    Mat3 m;
    if (node_[0].IsSequence()) {
      for (std::size_t r = 0; r < 3; ++r) m.row(static_cast<int>(r)) = at(r).vec3().transpose();
    } else {
      m = vec3().asDiagonal();
    }
    if (!is_symmetric_positive_definite(m)) fail("must be symmetric positive definite");
    return m;
  }

 private:
  // Read through const nodes: yaml-cpp's non-const operator[] adds the key it looks up.
  const YAML::Node& defaults() const { return defaults_; }
  bool own(const std::string& key) const { return node_.IsMap() && node()[key]; }
  bool inherited(const std::string& key) const { return defaults_.IsMap() && defaults()[key]; }

  YAML::Node node_;
  YAML::Node defaults_;
  std::string path_;
  const std::string* origin_;
  int line_ = -1;
};

}  // namespace quad::scenario_detail
