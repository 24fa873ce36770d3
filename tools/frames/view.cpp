// frames view: a record as one self-contained HTML page replaying it in 3-D (lib/viz/
// record_view.hpp). Reads Debian's three.js (libjs-three) to inline it, and writes the page.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "frames.hpp"
#include "stride/io/schema.hpp"
#include "stride/viz/record_view.hpp"

namespace stride::frames {

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw tool::ToolError(tool::kExitNoInput, "--three: cannot read " + path +
                                                  " (Debian's libjs-three: apt-get install "
                                                  "libjs-three)");
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void addView(tool::Tool& t) {
  struct Options {
    std::string output;
    std::string three = "/usr/share/javascript/three";
    double rate = 30.0;
    double map_rate = 1.0;
  };
  auto o = std::make_shared<Options>();
  auto& cmd = t.command("view",
                        "Write one self-contained HTML page replaying the record in 3-D "
                        "(three.js, no network)");
  auto& opt = cmd.options();
  opt.add("-o,--output", o->output, "The HTML file to write")->required()->type_name("FILE");
  opt.add("--rate", o->rate,
          "Robot poses, footholds, swing paths, plans and support polygons kept per second of "
          "simulated time",
          "Hz")
      ->check(CLI::PositiveNumber.description(""));
  opt.add("--map-rate", o->map_rate, "Elevation maps kept per second of simulated time", "Hz")
      ->check(CLI::PositiveNumber.description(""));
  opt.add("--three", o->three,
          "Folder of three.js r111: three.min.js and examples/js/controls/OrbitControls.js are "
          "inlined into the page")
      ->type_name("DIR");
  cmd.run([o](tool::Context& ctx) {
    const std::string three = readText(o->three + "/three.min.js");
    const std::string orbit = readText(o->three + "/examples/js/controls/OrbitControls.js");
    viz::ViewOptions options;
    options.rate = o->rate;
    options.map_rate = o->map_rate;
    viz::RecordView view(options);
    // The reader has checked every frame; what add() may still reject is a robot model that
    // lib/robot cannot build (malformed input too, named like frames report names it).
    std::uint64_t index = 0;
    ctx.forEachFrame([&](const io::Frame& f) {
      try {
        view.add(f);
      } catch (const std::runtime_error& e) {
        throw tool::ToolError(tool::kExitDataError, std::string(io::payloadName(f.type())) +
                                                        " frame " + std::to_string(index) + ": " +
                                                        e.what());
      }
      ++index;
    });
    std::ofstream out(o->output, std::ios::binary);
    const std::string title = "stride: " + std::filesystem::path(o->output).stem().string();
    if (out) out << view.page(title, three, orbit);
    out.close();
    if (!out) {
      throw tool::ToolError(tool::kExitIoError,
                            "cannot write " + o->output + ": " + std::strerror(errno));
    }
  });
}

}  // namespace stride::frames
