#pragma once
// Strict reading of a tool's --config YAML into plain config structs (map-fuse, map-score):
// every key must be known (a misspelt key is an error, not a silently kept default), every
// value must have the key's type, and the message names the file and the key's full path.
// An unreadable file exits 66, anything else wrong with it 64 (formats/README.md, "Exit status").
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/tool.hpp"
#include "stride/common/types.hpp"

namespace stride::tool {

class YamlSection {
 public:
  // The top level of a file; throws ToolError(66) when it can't be read, UsageError on invalid
  // YAML or a top level that is not a mapping. An empty file is an empty mapping.
  static YamlSection load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw ToolError(kExitNoInput, "cannot read config " + path);
    std::stringstream text;
    text << in.rdbuf();
    YAML::Node root;
    try {
      root = YAML::Load(text.str());
    } catch (const YAML::Exception& e) {
      throw UsageError("config " + path + ": invalid YAML at line " +
                       std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (!root.IsNull() && !root.IsMap()) {
      throw UsageError("config " + path + ": the top level must be a mapping of keys");
    }
    return YamlSection(root, "", path);
  }

  // An optional nested mapping `key:`; an absent key gives an empty section.
  YamlSection section(const std::string& key) {
    const YAML::Node n = take(key);
    if (n && !n.IsNull() && !n.IsMap()) fail(key, "expected a mapping of keys");
    return YamlSection(n, path(key), file_);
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

  // Throws UsageError naming the first key that no read() or section() asked for.
  void finish() const {
    if (!node_ || node_.IsNull()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (seen_.count(key) == 0) fail(key, "unknown key");
    }
  }

  // For values that parse but are out of range: "config FILE: key: why".
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw UsageError("config " + file_ + ": " + path(key) + ": " + why);
  }

 private:
  YamlSection(YAML::Node node, std::string prefix, std::string file)
      : node_(std::move(node)), prefix_(std::move(prefix)), file_(std::move(file)) {}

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
  std::string file_;
  std::set<std::string> seen_;
};

}  // namespace stride::tool
