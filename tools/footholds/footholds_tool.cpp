// footholds: the contact schedule, footholds and swing trajectories of thesis chapter 3 on the
// stream. Reads RobotModel (or --robot), RobotState, VelocityCommand (velocity and gait) and
// ElevationMap (map-score's layers); on each tick's RobotState runs lib/foothold's
// FootholdPlanner and writes ContactSchedule, Footholds and SwingTrajectories before forwarding
// the RobotState. Everything else is passed on.
#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "common/robot_source.hpp"
#include "common/tool.hpp"
#include "footholds/footholds_tool.hpp"
#include "footholds/frame_conversion.hpp"
#include "footholds/gait_library.hpp"
#include "footholds/planner_config.hpp"
#include "footholds/run_stats.hpp"

namespace {

using namespace stride;

struct Flags {
  std::string config;
  std::string gait = "trot";
  std::string gait_dir;
  bool no_terrain = false;
  bool stats = false;
};

}  // namespace

int stride::footholds::toolMain(int argc, char** argv) {
  tool::Tool t("footholds",
               "Plans the contact schedule, terrain-aware footholds and swing trajectories "
               "(thesis chapter 3).");
  tool::RobotSource robot(t);
  Flags flags;
  auto& o = t.options();
  o.add("--config", flags.config,
        "YAML file with the planner parameters: horizon, foothold and swing parameters "
        "(footholds(1), CONFIGURATION)")
      ->type_name("FILE");
  o.add("--gait", flags.gait,
        "Gait from the first tick until a VelocityCommand names another: a gait name of the gait "
        "directory or a gait file")
      ->type_name("NAME|FILE");
  o.add("--gait-dir", flags.gait_dir,
        "Directory of the gait files (*.yaml) a VelocityCommand may name; default the installed "
        "examples/gaits")
      ->type_name("DIR");
  o.flag("--no-terrain", flags.no_terrain,
         "Ignore the map: the perception-less baseline (LIP footholds, heights from the plane)");
  o.flag("--stats", flags.stats,
         "At the end of input, print a summary of the run to standard error (with --timing: "
         "tick times, terrain-aware and LIP-only)");
  t.consume<fb::VelocityCommand>();
  t.consume<fb::ElevationMap>();

  footholds::ToolConfig config;
  footholds::GaitLibrary gaits;
  t.onStart([&] {
    robot.loadFromFlags();
    if (!flags.config.empty()) footholds::readConfig(flags.config, config);
    config.planner.footholds.use_terrain = !flags.no_terrain;
    footholds::finishConfig(config);
    const std::string dir =
        flags.gait_dir.empty() ? footholds::defaultGaitDirectory() : flags.gait_dir;
    gaits = footholds::loadGaits(dir, flags.gait);
    config.planner.initial_gait = gaits.initial;
  });

  std::unique_ptr<foothold::FootholdPlanner> planner;
  foothold::PlannerInput input;
  foothold::TerrainMap map;
  footholds::PayloadWriter writer;
  footholds::RunStats stats;
  std::string requested;  // the last gait a VelocityCommand asked for
  std::string running;    // the gait of the last schedule
  std::set<std::string> unknown_gaits;
  double last_time = 0.0;
  bool warned_score = false, warned_elevation = false, warned_restart = false;

  // `initial`: the gait a VelocityCommand read before the planner starts asked for (it starts
  // at once: no gait is running yet to finish a cycle of), else --gait.
  const auto build = [&](const robot::RobotModel& model, double start, const std::string& initial) {
    foothold::PlannerConfig pc = footholds::plannerConfigFor(config, model);
    const bool known =
        std::any_of(gaits.gaits.begin(), gaits.gaits.end(), [&](const gait::GaitPattern& g) {
          return g.name == initial && g.legCount() == model.numLegs();
        });
    if (known) pc.initial_gait = initial;
    const int legs = model.numLegs();
    pc.footholds.default_offset.assign(legs, Position::Zero());
    if (config.nominal_stance) pc.footholds.default_offset = footholds::nominalStanceOffsets(model);
    {
      for (const auto& [name, offset] : config.default_offset) {
        const int leg = model.findLeg(name);
        if (leg < 0) {
          throw tool::UsageError("config " + flags.config + ": footholds.default_offset." + name +
                                 ": the robot has no such leg");
        }
        pc.footholds.default_offset[leg] = offset;
      }
    }
    planner = std::make_unique<foothold::FootholdPlanner>(
        footholds::gaitsForLegs(gaits, legs, model.parameters()), pc, start);
    input.resize(legs);
    requested = known ? initial : std::string();
    running.clear();
  };

  t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
    const robot::RobotModel& model = robot.require(tick);
    const double now = tick.stamp();
    const fb::VelocityCommand* cmd = tick.latest<fb::VelocityCommand>();
    const std::string commanded_gait =
        cmd != nullptr && cmd->gait() != nullptr ? cmd->gait()->str() : std::string();
    if (planner == nullptr || robot.changed()) {
      build(model, now, commanded_gait);
    } else if (now < last_time) {
      // A stream whose stamps start again (runs one after another): the schedule starts anew.
      if (!warned_restart) {
        tool::diagnostic(t.name(), "RobotState stamps went back at seq " +
                                       std::to_string(tick.seq()) + ": the schedule restarts");
        warned_restart = true;
      }
      build(model, now, commanded_gait);
    }
    last_time = now;

    // The command: zero velocity until a VelocityCommand arrives; its gait (if any) is
    // requested once per change and takes over at the next cycle boundary (lib/gait).
    input.command.setZero();
    if (cmd != nullptr) {
      input.command << cmd->v_x(), cmd->v_y(), cmd->omega_z();
      const std::string& gait = commanded_gait;
      if (!gait.empty() && gait != requested) {
        requested = gait;
        if (!planner->requestGait(gait, now) && unknown_gaits.insert(gait).second) {
          out.event(fb::EventLevel::Warning, "unknown_gait",
                    "footholds: VelocityCommand asks for gait '" + gait +
                        "', which is not in the gait directory; keeping the current gait");
        }
      }
    }

    const foothold::TerrainMap* terrain = nullptr;
    if (!flags.no_terrain) {
      if (const io::Frame* f = tick.latestFrame(fb::Payload::ElevationMap)) {
        const footholds::MapLayers have = footholds::viewMap(*f, map);
        if (!have.score_binary && !warned_score) {
          tool::diagnostic(t.name(),
                           "ElevationMap without a score_binary layer (is map-score before "
                           "footholds?): unsafe cells are not avoided");
          warned_score = true;
        }
        if (!have.elevation && !warned_elevation) {
          tool::diagnostic(t.name(),
                           "ElevationMap without an elevation layer: foothold heights come from "
                           "the plane of the feet");
          warned_elevation = true;
        }
        terrain = &map;
      }
    }

    footholds::fillPlannerInput(tick.state(), model, input);
    const auto start = std::chrono::steady_clock::now();
    planner->tick(input, terrain);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const foothold::FootholdResult& result = planner->footholds();
    stats.add(result, t.flags().timing ? seconds : -1.0);

    out.emit(writer.schedule(out.fbb(), *planner));
    out.emit(writer.footholds(out.fbb(), result));
    out.emit(writer.swings(out.fbb(), *planner));

    const std::string_view gait = planner->schedule().gait;
    if (!running.empty() && gait != running) {
      stats.gaitSwitch();
      out.event(fb::EventLevel::Info, "gait_switch",
                "footholds: gait " + running + " -> " + std::string(gait));
    }
    running.assign(gait.data(), gait.size());
    if (result.solve.kept_previous) {
      out.event(fb::EventLevel::Warning, "solver_failed",
                "footholds: foothold QP " + std::string(qp::toString(result.solve.status)) +
                    ", kept the previous footholds");
    }
  });

  t.onEnd([&](tool::Emitter&) {
    if (!flags.stats) return;
    for (const std::string& line : stats.lines(t.flags().timing)) {
      tool::diagnostic(t.name(), line);
    }
  });
  return t.run(argc, argv);
}
