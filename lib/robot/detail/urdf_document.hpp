#pragma once
// Private to libstride (lib/CMakeLists.txt does not install detail/): the urdfdom parse that
// lib/robot's loader and lib/sim's multibody builder share, so a URDF reads the same in both.
// urdfdom reports its problems through console_bridge and returns null; the parse collects them
// instead of letting the library print to stderr.
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <string_view>

#include "stride/common/types.hpp"

namespace stride::robot::detail {

struct UrdfDocument {
  urdf::ModelInterfaceSharedPtr model;  // null when the text is not a valid URDF
  std::string messages;  // the parser's warnings and errors and any exception, "; "-joined
};

UrdfDocument parseUrdfDocument(std::string_view urdf_text);

// A URDF origin as a rigid transform (its quaternion normalized).
Isometry3 toIsometry(const urdf::Pose& pose);

}  // namespace stride::robot::detail
