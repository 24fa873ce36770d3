#include "common/robot_source.hpp"

#include <string>
#include <utility>
#include <vector>

#include "stride/io/utf8.hpp"
#include "stride/robot/robot_error.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/robot_parameters.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::tool {

RobotSource::RobotSource(Tool& tool) {
  tool.options().add("--robot", urdf_path_,
                     "Robot URDF; overrides the RobotModel frame of the stream");
  tool.options().add("--robot-config", config_path_,
                     "Robot config YAML (leg and foot names, limits) for --robot");
  tool.consume<fb::RobotModel>();
}

std::unique_ptr<robot::RobotModel> loadRobot(const std::string& urdf_text,
                                             const std::string& config_text,
                                             const std::string& what) {
  // The texts travel in the RobotModel frame, whose strings must be UTF-8: a URDF or config
  // that is not is bad data here, not an internal error when the frame is built later.
  for (const auto& [text, name] : {std::pair<const std::string&, const char*>{urdf_text, "URDF"},
                                   {config_text, "robot config"}}) {
    if (const auto at = io::firstInvalidUtf8(text)) {
      throw ToolError(kExitDataError, what + ": the " + name + " is not valid UTF-8 (byte " +
                                          std::to_string(*at) + ")");
    }
  }
  try {
    return std::make_unique<robot::RobotModel>(robot::loadRobotModel(urdf_text, config_text));
  } catch (const robot::RobotModelError& e) {
    throw ToolError(kExitDataError, what + ": " + e.what());
  }
}

void RobotSource::loadFromFlags() {
  if (urdf_path_.empty()) {
    if (!config_path_.empty()) throw UsageError("--robot-config needs --robot");
    return;
  }
  robot::RobotDescription description;
  try {
    description = robot::readRobotDescription(urdf_path_, config_path_);
  } catch (const robot::RobotFileError& e) {
    throw ToolError(kExitNoInput, e.what());
  }
  model_ = loadRobot(description.urdf_text, description.config_text, urdf_path_);
  from_flags_ = true;
  changed_ = true;
}

const robot::RobotModel* RobotSource::get(const Tick& tick) {
  if (from_flags_) {
    changed_ = !reported_;
    reported_ = true;
    return model_.get();
  }
  changed_ = false;
  const io::Frame* frame = tick.latestFrame(fb::Payload::RobotModel);
  if (frame == nullptr) return nullptr;
  // A new RobotModel frame (one arrived during this tick) replaces the model.
  if (model_ == nullptr || tick.isNew(fb::Payload::RobotModel)) {
    const fb::RobotModel& m = *frame->payload<fb::RobotModel>();
    const std::string urdf = m.urdf() != nullptr ? m.urdf()->str() : std::string();
    const std::string config = m.config() != nullptr ? m.config()->str() : std::string();
    const std::string what = "RobotModel frame at seq " + std::to_string(frame->seq());
    model_ = loadRobot(urdf, config, what);
    if (m.parameters() != nullptr) {
      std::vector<robot::ParameterEntry> entries;
      for (const fb::RobotParameter* p : *m.parameters()) {
        robot::ParameterEntry e;
        e.name = p->name() != nullptr ? p->name()->str() : std::string();
        if (p->values() != nullptr) e.values.assign(p->values()->begin(), p->values()->end());
        entries.push_back(std::move(e));
      }
      try {
        robot::applyParameterEntries(*model_, entries);
      } catch (const robot::RobotModelError& e) {
        throw ToolError(kExitDataError, what + ": " + e.what());
      }
    }
    changed_ = true;
  }
  return model_.get();
}

const robot::RobotModel& RobotSource::require(const Tick& tick) {
  const robot::RobotModel* model = get(tick);
  if (model == nullptr) {
    throw ToolError(kExitDataError, "no RobotModel frame before the RobotState at seq " +
                                        std::to_string(tick.seq()) + " (and no --robot FILE)");
  }
  return *model;
}

flatbuffers::Offset<fb::RobotModel> buildRobotModelPayload(flatbuffers::FlatBufferBuilder& fbb,
                                                           const robot::RobotModel& model,
                                                           const std::string& urdf_text,
                                                           const std::string& config_text) {
  std::vector<std::string> legs, feet, joints;
  for (int i = 0; i < model.numLegs(); ++i) {
    legs.push_back(model.leg(i).name);
    feet.push_back(model.leg(i).foot_link);
  }
  for (int j = 0; j < model.numJoints(); ++j) joints.push_back(model.jointName(j));
  const auto name = fbb.CreateString(model.name());
  const auto urdf = fbb.CreateString(urdf_text);
  const auto config = fbb.CreateString(config_text);
  const auto leg_names = fbb.CreateVectorOfStrings(legs);
  const auto foot_names = fbb.CreateVectorOfStrings(feet);
  const auto joint_names = fbb.CreateVectorOfStrings(joints);
  std::vector<flatbuffers::Offset<fb::RobotParameter>> parameters;
  for (const robot::ParameterEntry& e : robot::parameterEntries(model)) {
    parameters.push_back(fb::CreateRobotParameter(
        fbb, fbb.CreateString(e.name), fbb.CreateString(e.unit), fbb.CreateVector(e.values),
        static_cast<fb::ParameterSource>(e.source), fbb.CreateString(e.rule)));
  }
  const auto parameter_vector = fbb.CreateVector(parameters);
  return fb::CreateRobotModel(fbb, name, urdf, config, leg_names, foot_names, joint_names,
                              parameter_vector);
}

}  // namespace stride::tool
