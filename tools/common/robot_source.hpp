#pragma once
// The robot a controller stage works with. `RobotModel` travels in the stream (sent
// once at its start, URDF and config as text), so every tool builds the same model without
// flags; `--robot FILE [--robot-config FILE]` overrides it. Errors follow the exit codes: a
// file that can't be read exits 66, a malformed URDF or config 65, both as one line naming
// the file and what is wrong.
//
//   tool::RobotSource robot(t);                 // declares --robot, --robot-config; consumes
//   t.onStart([&] { robot.loadFromFlags(); });  // RobotModel frames; errors before any I/O
//   t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
//     const robot::RobotModel& model = robot.require(tick);   // throws 65 when none arrived
//     ...
//   });
#include <memory>
#include <string>

#include "common/tool.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::tool {

class RobotSource {
 public:
  explicit RobotSource(Tool& tool);

  // Loads --robot/--robot-config when given (call from the tool's onStart).
  void loadFromFlags();
  // The model for this tick: the --robot one, or the one built from the latest RobotModel
  // frame (rebuilt when a new one arrives); nullptr when neither exists yet.
  const robot::RobotModel* get(const Tick& tick);
  // As get(), but a stream without any robot is malformed input (exit 65).
  const robot::RobotModel& require(const Tick& tick);
  // True when the last get() built a new model (the tool resizes its workspaces).
  bool changed() const { return changed_; }

 private:
  std::string urdf_path_;
  std::string config_path_;
  std::unique_ptr<robot::RobotModel> model_;
  bool from_flags_ = false;
  bool reported_ = false;  // the --robot model was handed out once (changed() was true)
  bool changed_ = false;
};

// Builds a RobotModel frame payload (URDF and config text, leg, foot and joint names) for
// `frames make RobotModel` and `simulate`.
flatbuffers::Offset<fb::RobotModel> buildRobotModelPayload(flatbuffers::FlatBufferBuilder& fbb,
                                                           const robot::RobotModel& model,
                                                           const std::string& urdf_text,
                                                           const std::string& config_text);

// Loads a model from text, turning the robot errors into ToolErrors (65) that name `what`.
std::unique_ptr<robot::RobotModel> loadRobot(const std::string& urdf_text,
                                             const std::string& config_text,
                                             const std::string& what);

}  // namespace stride::tool
