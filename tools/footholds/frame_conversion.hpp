#pragma once
// footholds' frames <-> lib/foothold structs: RobotState (+ the model's hips) into the planner's
// input, an ElevationMap into the TerrainMap views (zero copy), and the planner's schedule,
// footholds and swings into ContactSchedule, Footholds and SwingTrajectories payloads.
// Malformed input (sizes that disagree with the robot or the map) throws ToolError(65) naming
// the frame.
#include <string>
#include <vector>

#include <flatbuffers/flatbuffers.h>

#include "stride/foothold/foothold_planner.hpp"
#include "stride/formats/frame_generated.h"
#include "stride/io/frame.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::footholds {

// Fills `in` (sized for the model's legs) from the RobotState frame: time = the frame's stamp,
// base pose and velocity, hips from the model's b_p_hip, feet and their contacts.
void fillPlannerInput(const io::Frame& state, const robot::RobotModel& model,
                      foothold::PlannerInput& in);

// Per leg, the robot's nominal stance (its config's nominal joint positions, lib/robot's
// nominalConfiguration) as an offset (x, y in the base frame, m) of the foot from its hip: the
// "constant offset from the projection of the hip" of the default foothold (thesis 3.2).
std::vector<Position> nominalStanceOffsets(const robot::RobotModel& model);

// Which of the layers footholds reads the map has.
struct MapLayers {
  bool elevation = false, score_binary = false, normals = false;
};

// Points `map` at the frame's layers (elevation, score_binary, normal_x/y/z; absent ones stay
// null). Throws ToolError(65) on a map without cells, a bad resolution or a used layer whose
// size is not nx * ny.
MapLayers viewMap(const io::Frame& map_frame, foothold::TerrainMap& map);

// Maps lib/qp's status (and the planner's fallbacks) onto the frame's SolveStatus.
fb::SolveStatus solveStatus(const foothold::FootholdSolve& solve);

// Builds the three payloads. The builders keep their scratch vectors between ticks.
class PayloadWriter {
 public:
  flatbuffers::Offset<fb::ContactSchedule> schedule(flatbuffers::FlatBufferBuilder& fbb,
                                                    const foothold::FootholdPlanner& planner);
  flatbuffers::Offset<fb::Footholds> footholds(flatbuffers::FlatBufferBuilder& fbb,
                                               const foothold::FootholdResult& result);
  flatbuffers::Offset<fb::SwingTrajectories> swings(flatbuffers::FlatBufferBuilder& fbb,
                                                    const foothold::FootholdPlanner& planner);

 private:
  std::vector<fb::Interval> intervals_;
  std::vector<fb::Vec3> vertices_;
  std::vector<std::uint8_t> legs_;
  std::vector<flatbuffers::Offset<fb::LegSchedule>> leg_schedules_;
  std::vector<flatbuffers::Offset<fb::SupportPolygon>> polygons_;
  std::vector<flatbuffers::Offset<fb::LegFoothold>> leg_footholds_;
  std::vector<flatbuffers::Offset<fb::PolynomialSegment>> segments_;
  std::vector<flatbuffers::Offset<fb::SwingTrajectory>> trajectories_;
};

}  // namespace stride::footholds
