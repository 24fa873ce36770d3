// frames report: the evaluation of a recorded run (lib/report): a table, one JSON object
// (--json), or the per-tick series as CSV (--series) for the plots in examples/plots.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "frames.hpp"
#include "stride/io/json_writer.hpp"
#include "stride/io/number_format.hpp"
#include "stride/report/record_report.hpp"
#include "stride/robot/robot_error.hpp"

namespace stride::frames {

namespace {

// The few scenario keys a report needs (simulate(1) documents the file; simulate checks it).
report::ScenarioInfo readScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw tool::ToolError(tool::kExitNoInput, "--scenario: cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  report::ScenarioInfo s;
  s.name = std::filesystem::path(path).stem().string();
  try {
    const YAML::Node root = YAML::Load(text.str());
    s.duration = root["duration"] ? root["duration"].as<double>() : 10.0;  // simulate's default
    if (root["seed"]) s.seed = root["seed"].as<std::uint64_t>();
    if (const YAML::Node g = root["goal"]) {
      report::GoalRegion goal;
      if (g["x"]) goal.x_min = g["x"][0].as<double>(), goal.x_max = g["x"][1].as<double>();
      if (g["y"]) goal.y_min = g["y"][0].as<double>(), goal.y_max = g["y"][1].as<double>();
      s.goal = goal;
    }
    if (const YAML::Node f = root["fall"]) {
      if (f["min_height"]) s.fall_min_height = f["min_height"].as<double>();
      if (f["max_tilt"]) s.fall_max_tilt = f["max_tilt"].as<double>();
    }
  } catch (const YAML::Exception& e) {
    throw tool::UsageError("--scenario: " + path + ": " + e.msg);
  }
  return s;
}

void number(std::string& out, std::optional<double> v) {
  if (v && std::isfinite(*v)) {
    io::appendNumber(out, *v);
  } else {
    out += "null";
  }
}

std::string json(const report::Report& r, bool timing) {
  std::string o = "{\"scenario\":";
  if (r.scenario) {
    io::appendJsonString(o, *r.scenario);
  } else {
    o += "null";
  }
  o += ",\"success\":";
  o += r.success ? (*r.success ? "true" : "false") : "null";
  o += ",\"fell\":";
  o += r.fell ? "true" : "false";
  o += ",\"fell_time\":";
  number(o, r.fell_time);
  o += ",\"fell_reason\":";
  if (r.fell) {
    io::appendJsonString(o, r.fell_reason);
  } else {
    o += "null";
  }
  o += ",\"ticks\":" + std::to_string(r.ticks);
  auto field = [&](const char* name, std::optional<double> v) {
    o += ",\"";
    o += name;
    o += "\":";
    number(o, v);
  };
  field("sim_time", r.sim_time);
  field("distance", r.distance);
  field("vel_rms", r.vel_rms);
  field("yaw_rate_rms", r.yaw_rate_rms);
  field("zmp_margin_min", r.zmp_margin_min);
  o += ",\"motion_plans\":" + std::to_string(r.motion_plans);
  o += ",\"zmp_violations\":" + std::to_string(r.zmp_violations);
  field("zmp_violation_first", r.zmp_violation_first);
  o += ",\"zmp_violations_tracked\":" + std::to_string(r.zmp_violations_tracked);
  field("cop_margin_min", r.cop_margin_min);
  field("hip_foot_min", r.hip_foot_min);
  field("hip_foot_max", r.hip_foot_max);
  o += ",\"hip_foot_violations\":" + std::to_string(r.hip_foot_violations);
  field("d_min", r.d_min);
  field("d_max", r.d_max);
  field("slip_max", r.slip_max);
  field("slip_max_time", r.slip_max_time);
  o += ",\"events\":{";
  bool first = true;
  for (const auto& [code, n] : r.events) {
    if (!first) o += ',';
    first = false;
    io::appendJsonString(o, code);
    o += ':' + std::to_string(n);
  }
  o += '}';
  if (timing) {
    field("rtf", r.rtf);
    field("compute_rtf", r.compute_rtf);
    o += ",\"stage_ms\":{";
    first = true;
    for (const auto& [stage, t] : r.stage_ms) {
      if (!first) o += ',';
      first = false;
      io::appendJsonString(o, stage);
      o += ":{\"median\":";
      io::appendNumber(o, t.median_ms);
      o += ",\"max\":";
      io::appendNumber(o, t.max_ms);
      o += ",\"ticks\":" + std::to_string(t.ticks) + "}";
    }
    o += '}';
  }
  return o + "}\n";
}

std::string text(std::optional<double> v, const char* unit, int digits = 4) {
  if (!v || !std::isfinite(*v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f %s", digits, *v, unit);
  return buf;
}

std::string table(const report::Report& r, bool timing) {
  std::string o;
  auto row = [&](const char* name, const std::string& value) {
    char line[512];
    std::snprintf(line, sizeof line, "%-20s %s\n", name, value.c_str());
    o += line;
  };
  row("scenario", r.scenario.value_or("-"));
  row("success", r.success ? (*r.success ? "yes" : "no") : "unknown");
  row("fell", r.fell ? "yes at " + text(r.fell_time, "s", 3) + ": " + r.fell_reason : "no");
  row("ticks", std::to_string(r.ticks));
  row("sim_time", text(r.sim_time, "s", 3));
  row("distance", text(r.distance, "m", 3));
  row("vel_rms", text(r.vel_rms, "m/s"));
  row("yaw_rate_rms", text(r.yaw_rate_rms, "rad/s"));
  row("zmp_margin_min", text(r.zmp_margin_min, "m"));
  row("zmp_violations",
      std::to_string(r.zmp_violations) + " of " + std::to_string(r.motion_plans) + " plans" +
          (r.zmp_violation_first ? " (first at " + text(r.zmp_violation_first, "s", 3) + ")" : "") +
          "; " + std::to_string(r.zmp_violations_tracked) + " while in force");
  row("cop_margin_min", text(r.cop_margin_min, "m"));
  row("hip_foot_min", text(r.hip_foot_min, "m"));
  row("hip_foot_max", text(r.hip_foot_max, "m"));
  row("hip_foot_limits", r.d_min ? text(r.d_min, "m", 3) + " .. " + text(r.d_max, "m", 3) : "-");
  row("hip_foot_violations", std::to_string(r.hip_foot_violations));
  row("slip_max",
      r.slip_max ? text(r.slip_max, "m/s") + " at " + text(r.slip_max_time, "s", 4) : "-");
  std::string events;
  for (const auto& [code, n] : r.events)
    events += (events.empty() ? "" : " ") + code + "=" + std::to_string(n);
  row("events", events.empty() ? "-" : events);
  if (timing) {
    row("rtf", r.rtf ? text(r.rtf, "x", 2) : "- (no run_time: record with simulate --timing)");
    row("compute_rtf",
        r.compute_rtf ? text(r.compute_rtf, "x", 2) : "- (no compute_time: record with --timing)");
    for (const auto& [stage, t] : r.stage_ms) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "median %.3f ms, max %.3f ms over %llu ticks", t.median_ms,
                    t.max_ms, static_cast<unsigned long long>(t.ticks));
      row(("stage " + stage).c_str(), buf);
    }
  }
  return o;
}

void csvNumber(std::string& out, double v) {
  out += ',';
  io::appendNumber(out, v, io::NonFiniteStyle::Csv);
}

std::string seriesHeader(const std::vector<std::string>& legs) {
  std::string h =
      "stamp,seq,base_x,base_y,base_z,com_x,com_y,com_z,roll,pitch,yaw,v_x,v_y,omega_z,cmd_v_x,"
      "cmd_v_y,cmd_omega_z,in_vel_rms,height,cop_x,cop_y,cop_margin,zmp_x,zmp_y,zmp_margin,d_min,"
      "d_max";
  for (const std::string& l : legs) h += ",hip_foot_" + l;
  for (const std::string& l : legs) h += ",contact_" + l;
  for (const std::string& l : legs) h += ",slip_" + l;
  return h + '\n';
}

void seriesRow(std::string& o, const report::TickSample& s, const report::Report& r) {
  io::appendNumber(o, s.stamp, io::NonFiniteStyle::Csv);
  o += ',';
  io::appendNumber(o, s.seq);
  for (int i = 0; i < 3; ++i) csvNumber(o, s.base(i));
  for (int i = 0; i < 3; ++i) csvNumber(o, s.com(i));
  csvNumber(o, s.roll);
  csvNumber(o, s.pitch);
  csvNumber(o, s.yaw);
  csvNumber(o, s.v_heading.x());
  csvNumber(o, s.v_heading.y());
  csvNumber(o, s.omega_z);
  csvNumber(o, s.cmd_v_x);
  csvNumber(o, s.cmd_v_y);
  csvNumber(o, s.cmd_omega_z);
  o += s.in_vel_rms ? ",1" : ",0";
  csvNumber(o, s.height);
  csvNumber(o, s.cop.x());
  csvNumber(o, s.cop.y());
  csvNumber(o, s.cop_margin);
  csvNumber(o, s.zmp.x());
  csvNumber(o, s.zmp.y());
  csvNumber(o, s.zmp_margin);
  csvNumber(o, r.d_min.value_or(std::nan("")));
  csvNumber(o, r.d_max.value_or(std::nan("")));
  for (double d : s.hip_foot) csvNumber(o, d);
  for (bool c : s.contact) o += c ? ",1" : ",0";
  for (double v : s.slip) csvNumber(o, v);
  o += '\n';
}

}  // namespace

void addReport(tool::Tool& t) {
  struct Options {
    bool series = false;
    std::string scenario;
    double settle = 1.0;
  };
  auto o = std::make_shared<Options>();
  auto& cmd = t.command("report",
                        "Evaluate a record: success, falls, velocity tracking, ZMP margin, "
                        "hip-to-foot limits, slip; --timing adds rtf and stage times");
  cmd.options().flag("--series", o->series,
                     "Write one CSV row per RobotState (the plots' data) instead of the report");
  cmd.options().add("--scenario", o->scenario,
                    "Scenario YAML for the goal and fall limits when the record has no "
                    "scenario Event");
  cmd.options()
      .add("--settle", o->settle, "Seconds after each VelocityCommand left out of vel_rms", "s")
      ->check(CLI::NonNegativeNumber);
  cmd.run([o](tool::Context& ctx) {
    report::ReportOptions ro;
    ro.settle_time = o->settle;
    ro.keep_series = o->series;
    if (!o->scenario.empty()) ro.scenario = readScenario(o->scenario);
    report::RecordEvaluator eval(ro);
    ctx.forEachFrame([&](const io::Frame& f) {
      try {
        eval.add(f);
      } catch (const robot::RobotModelError& e) {
        throw tool::ToolError(tool::kExitDataError,
                              "RobotModel frame " + std::to_string(f.index()) + ": " + e.what());
      } catch (const std::invalid_argument& e) {
        throw tool::ToolError(tool::kExitDataError,
                              "frame " + std::to_string(f.index()) + ": " + e.what());
      }
    });
    const report::Report r = eval.finish();
    if (o->series) {
      std::string out = seriesHeader(eval.legNames());
      for (const report::TickSample& s : eval.series()) seriesRow(out, s, r);
      ctx.out().writeRaw(out);
      return;
    }
    ctx.out().writeRaw(ctx.flags().json ? json(r, ctx.flags().timing)
                                        : table(r, ctx.flags().timing));
  });
}

}  // namespace stride::frames
