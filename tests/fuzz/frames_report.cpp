// libFuzzer target: `frames report`, the consumer of whole loop records. Every input is given
// to the real subcommand as its FILE (binary or JSON Lines); the seeds (corpus/frames_report)
// are short closed-loop records. The answer must be 0 or 65, never 70 or a crash.
#include "frames/frames.hpp"
#include "fuzz_support.hpp"

namespace {

int framesReport(int argc, char** argv) {
  stride::tool::Tool t("frames", "Look at, convert, cut and make stride streams.");
  stride::frames::addReport(t);
  return t.run(argc, argv);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static stride::fuzz::InputFile input("frames_report");
  const std::string& path = input.write(data, size);
  const int status = stride::fuzz::runTool(framesReport, {"frames", "report", path});
  stride::fuzz::requireStatus("frames report", status, {0, 65});
  return 0;
}
