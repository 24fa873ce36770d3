// map-score: the map processing of thesis 2.1. Reads ElevationMap (the latest one) and
// RobotState; on the tick a new map arrived, fills its holes, computes normals, slope,
// curvature, roughness, uncertainty and the foothold scores (Eq. 2.1, Eq. 2.2) on the sub-map
// around the robot and writes that map in place of the incoming one. `--png` draws layers of it.
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "common/tool.hpp"
#include "map-score/map_picture.hpp"
#include "map-score/map_scorer.hpp"
#include "map-score/score_config.hpp"
#include "map-score/map_score_tool.hpp"

namespace {

using namespace stride;

struct Flags {
  map::ProcessingConfig processing;
  std::string config;
  std::string png;
  std::vector<std::string> layers = {"elevation", "normal_z", "score_binary"};
  std::string colormap = "turbo";
  int cell_pixels = 0;
};

}  // namespace

int stride::mapscore::toolMain(int argc, char** argv) {
  tool::Tool t("map-score",
               "Adds inpainted elevation, normals, slope, curvature, roughness, uncertainty and "
               "foothold scores to the elevation map (thesis 2.1).");
  Flags flags;
  auto& o = t.options();
  o.add("--config", flags.config,
        "YAML file with the processing parameters: sub-map, inpainting, normal radius, score "
        "weights, critical values, threshold (map-score(1), CONFIGURATION)")
      ->type_name("FILE");
  o.add("--png", flags.png,
        "Draw --layer of the last scored map into this PNG at the end of input; a %d in the "
        "name (or %0Nd) writes every scored map, numbered from 0")
      ->type_name("FILE");
  o.add("--layer", flags.layers, "With --png: layers to draw side by side")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->type_name("NAME")
      ->default_str("elevation,normal_z,score_binary");
  o.add("--colormap", flags.colormap, "With --png: colour map of the layers", "",
        {"turbo", "viridis", "gray"});
  o.add("--cell-pixels", flags.cell_pixels,
        "With --png: pixels per cell side; 0 = the smallest giving a map of at least 360 px", "px")
      ->check(CLI::Range(0, 64).description(""));

  std::unique_ptr<mapscore::MapScorer> scorer;
  std::unique_ptr<mapscore::PictureWriter> pictures;
  t.onStart([&] {
    if (!flags.config.empty()) mapscore::readConfig(flags.config, flags.processing);
    try {
      scorer = std::make_unique<mapscore::MapScorer>(flags.processing);
    } catch (const std::invalid_argument& e) {
      throw tool::UsageError(e.what());
    }
    if (flags.png.empty()) {
      if (t.cli().get_option("--layer")->count() > 0 ||
          t.cli().get_option("--colormap")->count() > 0 ||
          t.cli().get_option("--cell-pixels")->count() > 0) {
        throw tool::UsageError("--layer, --colormap and --cell-pixels go with --png");
      }
      return;
    }
    map::RenderOptions options;
    options.cell_pixels = flags.cell_pixels;
    options.colormap = flags.colormap == "viridis" ? map::Colormap::kViridis
                       : flags.colormap == "gray"  ? map::Colormap::kGray
                                                   : map::Colormap::kTurbo;
    pictures = std::make_unique<mapscore::PictureWriter>(flags.png, flags.layers, options);
  });

  // The incoming map is replaced by the scored one: downstream sees one map per update.
  t.consume<fb::ElevationMap>(tool::Forward::No);
  io::Frame pending;  // the map waiting for its tick (of several in one tick, the last)
  Position p_w_robot = Position::Constant(std::numeric_limits<double>::quiet_NaN());
  io::FrameBuilder builder;
  io::Frame scored;  // the last map written
  int scored_count = 0;
  const auto score = [&](double stamp, std::uint64_t seq, tool::Emitter& out) {
    const auto start = std::chrono::steady_clock::now();
    builder.reset();
    const auto payload = scorer->score(pending, p_w_robot, builder.fbb());
    std::optional<double> compute_time;
    if (t.flags().timing) {
      compute_time =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    builder.finish(payload, {stamp, seq, "map-score", compute_time}, scored);
    out.forward(scored);
    pending.clear();
    if (pictures && pictures->perMap()) pictures->write(scored, pictures->fileName(scored_count));
    ++scored_count;
  };
  t.onFrame([&](const io::Frame& f, tool::Emitter&) {
    if (f.type() != fb::Payload::ElevationMap) return;
    scorer->check(f);
    pending = f;
  });
  t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
    if (const fb::Pose* base = tick.robotState().base_pose()) {
      p_w_robot = Position(base->position().x(), base->position().y());
    }
    if (!pending.empty()) score(tick.stamp(), tick.seq(), out);
  });
  t.onEnd([&](tool::Emitter& out) {
    // A map no RobotState followed (a map-fuse --pcd stream): scored around the last known
    // robot position (or the map's centre), with its own stamp.
    if (!pending.empty()) score(pending.stamp(), pending.seq(), out);
    if (!pictures || pictures->perMap()) return;
    if (scored.empty()) {
      // Nothing to draw is not an error (an input without maps); it is said once.
      tool::diagnostic(t.name(), "no ElevationMap in the input: " + flags.png + " not written");
      return;
    }
    pictures->write(scored, pictures->fileName(0));
  });
  return t.run(argc, argv);
}
