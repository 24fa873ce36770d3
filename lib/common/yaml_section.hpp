#pragma once
// Strict reading of a YAML configuration into plain config structs, for lib/ and tools/ alike:
// every key must be known (a misspelt key is an error, not a silently kept default), every
// value must have the key's type, and the message names the document and the key's full path:
// "<label>: <key.path>: <why>". yaml-cpp parses; this adds what it leaves to the caller (the
// unknown-key check, finite numbers, the key path). Header-only, so it needs yaml-cpp on the
// include and link line of whoever includes it (libstride links it privately).
//
// No I/O: the caller reads the text (tools/common/config_file.hpp for a tool's --config).
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "stride/common/config_error.hpp"
#include "stride/common/types.hpp"

namespace stride {

// A mapping key's name, or nullopt for a complex key (`? [a, b]: 1`), which has none:
// as<std::string>() on it throws yaml-cpp's bad conversion, which a tool would take for an
// internal error (exit 70) instead of bad input. Every reader that iterates keys goes through
// this and reports kComplexKeyMessage in its own error type.
inline constexpr const char* kComplexKeyMessage =
    "a key must be a plain name, not a sequence or a mapping";
inline std::optional<std::string> plainKeyName(const YAML::Node& key) {
  if (!key.IsScalar()) return std::nullopt;
  return key.Scalar();
}

class YamlSection {
 public:
  // The top level of a document. `label` names it in every message (a tool's "config FILE").
  // Throws ConfigError on invalid YAML or a top level that is not a mapping; an empty document
  // is an empty mapping.
  static YamlSection parse(const std::string& text, const std::string& label) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw ConfigError(label + ": invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " +
                        e.msg);
    }
    if (!root.IsNull() && !root.IsMap()) {
      throw ConfigError(label + ": the top level must be a mapping of keys");
    }
    return YamlSection(root, "", label);
  }

  // An optional nested mapping `key:`; an absent key gives an empty section.
  YamlSection section(const std::string& key) {
    const YAML::Node n = take(key);
    if (n && !n.IsNull() && !n.IsMap()) fail(key, "expected a mapping of keys");
    return YamlSection(n, path(key), label_);
  }

  // Reads `key` into value when present (value keeps its default otherwise).
  // Every number a config holds must be finite: NaN passes every range check after it.
  void read(const std::string& key, double& value) {
    scalar(key, "a number", [&](const YAML::Node& n) {
      value = n.as<double>();
      if (!std::isfinite(value)) fail(key, "expected a finite number, got '" + n.Scalar() + "'");
    });
  }
  void read(const std::string& key, int& value) {
    scalar(key, "an integer", [&](const YAML::Node& n) { value = n.as<int>(); });
  }
  void read(const std::string& key, bool& value) {
    scalar(key, "true or false", [&](const YAML::Node& n) { value = n.as<bool>(); });
  }
  void read(const std::string& key, std::string& value) {
    scalar(key, "a string", [&](const YAML::Node& n) { value = n.as<std::string>(); });
  }
  // A 3-vector written [x, y, z].
  void read(const std::string& key, Vector3& value) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsSequence() || n.size() != 3) fail(key, "expected [x, y, z]");
    try {
      for (int i = 0; i < 3; ++i) value[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected [x, y, z] of numbers");
    }
    if (!value.allFinite()) fail(key, "expected [x, y, z] of finite numbers");
  }

  // The names of this mapping's keys, in file order, for sections whose keys are data (a
  // robot's leg names); a complex key is a ConfigError (plainKeyName).
  std::vector<std::string> keys() const {
    std::vector<std::string> names;
    if (!node_ || node_.IsNull()) return names;
    for (const auto& kv : node_) {
      std::optional<std::string> name = plainKeyName(kv.first);
      if (!name)
        throw ConfigError(label_ + ": " + (prefix_.empty() ? "top level" : prefix_) + ": " +
                          kComplexKeyMessage);
      names.push_back(std::move(*name));
    }
    return names;
  }

  // Throws ConfigError naming the first key that no read() or section() asked for.
  void finish() const {
    for (const std::string& key : keys())
      if (seen_.count(key) == 0) fail(key, "unknown key");
  }

  // For values that parse but are out of range: "<label>: key: why".
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ConfigError(label_ + ": " + path(key) + ": " + why);
  }

 private:
  YamlSection(YAML::Node node, std::string prefix, std::string label)
      : node_(std::move(node)), prefix_(std::move(prefix)), label_(std::move(label)) {}

  std::string path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  YAML::Node take(const std::string& key) {
    seen_.insert(key);
    if (!node_ || node_.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& node = node_;  // const: a lookup must not insert the key
    return node[key];
  }
  void scalar(const std::string& key, const char* expected,
              const std::function<void(const YAML::Node&)>& assign) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsScalar()) fail(key, std::string("expected ") + expected);
    try {
      assign(n);
    } catch (const YAML::Exception&) {
      fail(key, std::string("expected ") + expected + ", got '" + n.Scalar() + "'");
    }
  }

  YAML::Node node_;
  std::string prefix_;
  std::string label_;
  std::set<std::string> seen_;
};

}  // namespace stride
