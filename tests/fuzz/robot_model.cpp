// libFuzzer target: the URDF text and robot config YAML a RobotModel frame carries, loaded as
// every controller stage loads them (tools/common's loadRobot: lib/robot's URDF loader and
// config parser). An input is the URDF, a NUL byte, then the config (no NUL: URDF only). A
// model that loads must give its parameter table and fit in a RobotModel frame; anything else
// must be ToolError 65 (malformed data), never a crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/robot_source.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/robot/robot_parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stride;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string urdf = input.substr(0, nul);
  const std::string config = nul == std::string::npos ? std::string() : input.substr(nul + 1);
  std::unique_ptr<robot::RobotModel> model;
  try {
    model = tool::loadRobot(urdf, config, "fuzz");
  } catch (const tool::ToolError& e) {
    if (e.exitCode() != tool::kExitDataError) std::abort();
    return 0;
  }
  // What simulate and `frames make RobotModel` write, and every stage reads back. (Applying
  // the table back, robot::applyParameterEntries, is left to the tool targets: it re-derives
  // the parameters and took ~15 s per input under ASan.)
  const std::vector<robot::ParameterEntry> entries = robot::parameterEntries(*model);
  if (entries.empty()) std::abort();
  io::FrameBuilder builder;
  io::Frame frame;
  builder.finish(tool::buildRobotModelPayload(builder.fbb(), *model, urdf, config),
                 {0.0, 0, "fuzz", std::nullopt}, frame);
  return 0;
}
