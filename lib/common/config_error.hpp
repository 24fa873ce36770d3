#pragma once
// The error of a configuration document (a tool's --config, a robot config, a scenario) that is
// not valid YAML or whose keys or values are wrong. what() is the whole one-line message naming
// the document and the key; a tool reports it with exit status 64 (Tool::run).
#include <stdexcept>

namespace stride {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stride
