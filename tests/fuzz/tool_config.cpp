// libFuzzer target: the YAML configuration files of the filters. Every input is given as
// `--config FILE` to map-fuse, map-score, footholds, com-plan and wbc-step, and as
// `--gait FILE` to footholds, each on an empty stream, so the real reading and checking of
// the tool's onStart runs. A config named on the command line is answered 0 or 64 (a gait file
// 64 or 65), never 70 or a crash.
#include "com-plan/com_plan_tool.hpp"
#include "footholds/footholds_tool.hpp"
#include "fuzz_support.hpp"
#include "map-fuse/map_fuse_tool.hpp"
#include "map-score/map_score_tool.hpp"
#include "wbc-step/wbc_step_tool.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stride;
  static fuzz::InputFile config("tool_config");
  static fuzz::InputFile empty("empty_stream");
  const std::string& path = config.write(data, size);
  const std::string& stream = empty.path();
  const struct {
    const char* name;
    fuzz::ToolMain tool_main;
  } tools[] = {{"map-fuse", mapfuse::toolMain},
               {"map-score", mapscore::toolMain},
               {"footholds", footholds::toolMain},
               {"com-plan", complan::toolMain},
               {"wbc-step", wbcstep::toolMain}};
  for (const auto& t : tools) {
    fuzz::requireStatus(t.name, fuzz::runTool(t.tool_main, {t.name, "--config", path, stream}),
                        {0, 64});
  }
  fuzz::requireStatus("footholds --gait",
                      fuzz::runTool(footholds::toolMain, {"footholds", "--gait", path, stream}),
                      {0, 64, 65});
  return 0;
}
