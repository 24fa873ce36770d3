// libFuzzer target: map-fuse's frame consumer. Every input is a stream (binary or JSON Lines, as
// the tool detects it) given to the real tool as its FILE; the seeds (corpus/map_fuse) are
// frames cut from a closed-loop record. The tool must answer 0 (a stream it can use) or 65
// (malformed data, one line), never an internal error (70) or a crash, leak or undefined behaviour.
#include "fuzz_support.hpp"
#include "map-fuse/map_fuse_tool.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static stride::fuzz::InputFile input("map_fuse");
  const std::string& path = input.write(data, size);
  // The robot self-filter costs ~12 s per one-cloud seed under ASan (0.5 s without): it runs
  // on every 8th input only, chosen by the input's size, so the rest of the consumer gets its
  // share of the executions.
  const int status = size % 8 == 0
                         ? stride::fuzz::runTool(stride::mapfuse::toolMain, {"map-fuse", path})
                         : stride::fuzz::runTool(stride::mapfuse::toolMain,
                                                 {"map-fuse", "--no-self-filter", path});
  stride::fuzz::requireStatus("map-fuse", status, {0, 65});
  return 0;
}
