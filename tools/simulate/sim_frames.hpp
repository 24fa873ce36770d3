#pragma once
// simulate's frames, built from lib/sim's plain structs (formats/README.md, every field).
#include <string>
#include <vector>

#include "stride/io/frame.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/sim/simulation.hpp"

namespace stride::simulate {

inline constexpr const char* kSource = "simulate";

io::Frame robotModelFrame(io::FrameBuilder& b, const sim::Simulation& sim);
io::Frame robotStateFrame(io::FrameBuilder& b, const sim::Simulation& sim,
                          std::optional<double> compute_time);
io::Frame pointCloudFrame(io::FrameBuilder& b, const sim::Simulation& sim,
                          const std::vector<float>& points_s, const Isometry3& w_T_s,
                          std::optional<double> compute_time);
io::Frame velocityCommandFrame(io::FrameBuilder& b, const sim::Simulation& sim,
                               const sim::VelocityCommandEntry& command);
io::Frame eventFrame(io::FrameBuilder& b, const sim::Simulation& sim, const sim::SimEvent& e);
// The Info Event "scenario" of tick 0 (lib/report/scenario_info.hpp): name, seed, duration,
// goal and fall limits, so a record can be evaluated without its scenario file.
io::Frame scenarioEventFrame(io::FrameBuilder& b, const sim::Simulation& sim);
// With --timing, the last frame of a run: the Info Event "run_time" whose compute_time is the
// run's wall-clock time from the first frame to the end of the last tick (frames report: rtf).
io::Frame runTimeEventFrame(io::FrameBuilder& b, const sim::Simulation& sim, double wall);
// The Terrain of tick 0: the heightfield the physics and the sensor share, at full resolution,
// and the friction regions clipped to it.
io::Frame terrainFrame(io::FrameBuilder& b, const sim::Simulation& sim);

}  // namespace stride::simulate
