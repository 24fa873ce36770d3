#pragma once
// The time grid of the plan: support phases split into spline segments ("one or more per support
// phase", 4.2.1) and the sample instants at which costs and constraints are evaluated.
#include <vector>

#include "stride/motion/motion_types.hpp"

namespace stride::motion {

struct Segment {
  double start = 0.0;     // relative to the plan start (s)
  double duration = 0.0;  // s
  int phase = 0;          // index into MotionInput::phases
  bool flight = false;    // the phase has no support: ballistic motion
};

// Splits each phase into ceil(duration / max_segment_duration) equal segments. Phases shorter
// than 1e-6 s are dropped, and so is a last phase shorter than min_last_phase (a sliver at the
// horizon's end would make a badly conditioned spline for no information).
std::vector<Segment> segmentHorizon(const std::vector<SupportPhase>& phases,
                                    double max_segment_duration, double min_last_phase = 0.0);
// The same into `segments` (cleared; its storage is reused, so per tick no heap once grown).
void segmentHorizon(const std::vector<SupportPhase>& phases, double max_segment_duration,
                    double min_last_phase, std::vector<Segment>& segments);

struct Sample {
  int segment = 0;
  double t_local = 0.0;     // time inside the segment
  double t = 0.0;           // relative to the plan start
  bool cost = false;        // carries the sampled costs (each instant once)
  bool constraint = false;  // carries ZMP and kinematic constraints
  bool first_of_segment = false;
};

// max(3, ceil(duration / sample_interval) + 1) equally spaced instants per segment, both ends
// included (a junction appears twice, once per segment, so the ZMP is checked in both polygons).
// Costs use each instant once. ZMP and kinematic constraints skip flight segments and the ends of a
// stance segment that touch a flight phase (the contact force vanishes there by construction).
std::vector<Sample> sampleHorizon(const std::vector<Segment>& segments, double sample_interval);
void sampleHorizon(const std::vector<Segment>& segments, double sample_interval,
                   std::vector<Sample>& samples);  // into samples, reusing its storage

}  // namespace stride::motion
