// libFuzzer target: footholds's frame consumer. Every input is a stream (binary or JSON Lines, as
// the tool detects it) given to the real tool as its FILE; the seeds (corpus/footholds) are
// frames cut from a closed-loop record. The tool must answer 0 (a stream it can use) or 65
// (malformed data, one line), never an internal error (70) or a crash, leak or undefined behaviour.
#include "footholds/footholds_tool.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static stride::fuzz::InputFile input("footholds");
  const std::string& path = input.write(data, size);
  const int status = stride::fuzz::runTool(stride::footholds::toolMain, {"footholds", path});
  stride::fuzz::requireStatus("footholds", status, {0, 65});
  return 0;
}
