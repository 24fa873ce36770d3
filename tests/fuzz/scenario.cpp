// libFuzzer target: simulate's scenario YAML (lib/sim's parseScenario, as simulate calls it).
// The files a scenario names are served from the examples/ folder only (anything else reads as
// missing), so a hostile scenario can't make the target open /dev/zero or a FIFO. Every input
// must parse or throw ScenarioError (exit status 64, 65 or 66 in simulate), never anything else.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stride/sim/scenario.hpp"

namespace {

const std::filesystem::path& examples() {
  static const std::filesystem::path dir =
      std::filesystem::canonical(std::filesystem::path(STRIDE_SOURCE_DIR) / "examples");
  return dir;
}

// simulate's readFile, restricted to regular files under examples/.
std::string readExample(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::canonical(path, ec);
  const std::string prefix = examples().string() + "/";
  if (ec || real.string().rfind(prefix, 0) != 0 || !std::filesystem::is_regular_file(real, ec)) {
    throw std::runtime_error("not an example file");
  }
  std::ifstream in(real, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string dir = (examples() / "scenarios").string();
  try {
    stride::sim::parseScenario(text, "fuzz.yaml", dir, readExample, true);
  } catch (const stride::sim::ScenarioError& e) {
    if (e.exitCode() != 64 && e.exitCode() != 65 && e.exitCode() != 66) std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario: %s escaped parseScenario: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
