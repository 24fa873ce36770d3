// frames robot URDF [--robot-config FILE]: every robot-dependent parameter the tools use, as
// lib/robot resolves it for that robot (from the URDF, then the config, then a derivation),
// one line each with its unit and source; with --json one JSON object per parameter, the
// fields of formats/frame.fbs RobotParameter.
#include <cstdio>

#include "common/robot_source.hpp"
#include "frames.hpp"
#include "stride/io/json_writer.hpp"
#include "stride/io/number_format.hpp"
#include "stride/robot/robot_error.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/robot_parameters.hpp"

namespace stride::frames {

namespace {

std::string values(const std::vector<double>& v, const char* separator) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) s += separator;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v[k]);
    s += buf;
  }
  return s;
}

}  // namespace

void addRobot(tool::Tool& t) {
  struct Values {
    std::string urdf, config;
  };
  auto v = std::make_shared<Values>();
  auto& cmd = t.command("robot", "The robot parameters the tools use, with their sources");
  cmd.noInputs();
  cmd.cli().add_option("urdf", v->urdf, "Robot URDF file")->required();
  cmd.options().add("--robot-config", v->config, "Robot config YAML (names, stance, limits)");
  cmd.run([v](tool::Context& ctx) {
    robot::RobotDescription d;
    try {
      d = robot::readRobotDescription(v->urdf, v->config);
    } catch (const robot::RobotFileError& e) {
      throw tool::ToolError(tool::kExitNoInput, e.what());
    }
    const auto model = tool::loadRobot(d.urdf_text, d.config_text, v->urdf);
    std::string out;
    if (!ctx.flags().json) {
      char head[160];
      std::snprintf(head, sizeof head, "robot %s: %d legs, %d joints, %.6g kg\n",
                    model->name().c_str(), model->numLegs(), model->numJoints(),
                    model->totalMass());
      out += head;
    }
    for (const robot::ParameterEntry& e : robot::parameterEntries(*model)) {
      const std::string_view source = robot::toString(e.source);
      if (ctx.flags().json) {
        out += "{\"name\":";
        io::appendJsonString(out, e.name);
        out += ",\"unit\":";
        io::appendJsonString(out, e.unit);
        out += ",\"values\":[";
        for (std::size_t k = 0; k < e.values.size(); ++k) {
          if (k > 0) out += ',';
          io::appendNumber(out, e.values[k]);
        }
        out += "],\"source\":";
        io::appendJsonString(out, source);
        out += ",\"rule\":";
        io::appendJsonString(out, e.rule);
        out += "}\n";
        continue;
      }
      char line[512];
      std::snprintf(line, sizeof line, "%-26s %-8s %-8.*s %s", e.name.c_str(), e.unit.c_str(),
                    static_cast<int>(source.size()), source.data(), values(e.values, " ").c_str());
      out += line;
      out += "    # " + e.rule + "\n";
    }
    ctx.out().writeRaw(out);
  });
}

}  // namespace stride::frames
