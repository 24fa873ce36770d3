// libFuzzer target: wbc-step's frame consumer. Every input is a stream (binary or JSON Lines, as
// the tool detects it) given to the real tool as its FILE; the seeds (corpus/wbc_step) are
// frames cut from a closed-loop record. The tool must answer 0 (a stream it can use) or 65
// (malformed data, one line), never an internal error (70) or a crash, leak or undefined behaviour.
#include "fuzz_support.hpp"
#include "wbc-step/wbc_step_tool.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static stride::fuzz::InputFile input("wbc_step");
  const std::string& path = input.write(data, size);
  const int status = stride::fuzz::runTool(stride::wbcstep::toolMain, {"wbc-step", path});
  stride::fuzz::requireStatus("wbc-step", status, {0, 65});
  return 0;
}
