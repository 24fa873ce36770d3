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
  bool constraint = false;  // carries the ZMP and normal-force constraints
  bool kinematic = false;   // also carries the kinematic constraints
  double share = 1.0;       // 1 / the ZMP grid's refinement: a softened row's part of its weight
  bool first_of_segment = false;
};

// The fewest ZMP samples per segment. On flat ground with constant height a ZMP row of a quintic
// segment is a polynomial of degree 5 in t (x - z x_ddot / g), of degree 8 with the height's
// motion. At 9 equally spaced instants the samples pin such a polynomial down, so a ZMP held in
// its band at the samples stays near it between them. With the old 3 per segment a 40 ms
// segment's ZMP swung 10-40 cm off a trot's diagonal between samples 20 ms apart.
inline constexpr int kMinZmpSamplesPerSegment = 9;

// The cost grid: max(3, ceil(duration / sample_interval) + 1) equally spaced instants per
// segment, both ends included (a junction appears twice, once per segment, so the ZMP is checked
// in both polygons); costs use each instant once and kinematic constraints sit on it. The ZMP
// grid refines it by an integer factor until its spacing is at most zmp_sample_interval and a
// segment has at least kMinZmpSamplesPerSegment instants; the refined instants carry only the
// ZMP and normal-force constraints. Constraints skip flight segments and the ends of a stance
// segment that touch a flight phase (the contact force vanishes there by construction).
std::vector<Sample> sampleHorizon(const std::vector<Segment>& segments, double sample_interval,
                                  double zmp_sample_interval);
void sampleHorizon(const std::vector<Segment>& segments, double sample_interval,
                   double zmp_sample_interval,
                   std::vector<Sample>& samples);  // into samples, reusing its storage

}  // namespace stride::motion
