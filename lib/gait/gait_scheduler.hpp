#pragma once
// The contact schedule (thesis Fig. 1.1: "the foot contact schedule for locomotion is defined by
// the selected gait pattern"): maps simulation time to the gait phase, each leg's contact state
// and its swing or stance phase, and lists the contact intervals and the support phases over a
// planning horizon. A requested gait takes over at the next cycle boundary of the running gait.
//
// Switching rule (no jump in any leg's contact state at the switch): a swing of the old gait that
// is in the air at the boundary is finished as planned; a swing of the new gait that would
// already be in progress at the boundary (one that wraps over the cycle boundary) is skipped,
// and so is any new swing that would start before the leg's old swing has landed. So a leg only
// lifts off or touches down at the instants one of the two gaits prescribes.
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "stride/gait/gait_pattern.hpp"

namespace stride::gait {

// A time interval [start, end), simulation time (s).
struct Interval {
  double start = 0.0;
  double end = 0.0;
};

// One swing of one leg, simulation time (s). Both NaN when there is none.
struct SwingTiming {
  double liftoff = std::numeric_limits<double>::quiet_NaN();
  double touchdown = std::numeric_limits<double>::quiet_NaN();
  bool valid() const { return liftoff == liftoff; }  // not NaN
  double duration() const { return touchdown - liftoff; }
};

struct LegSchedule {
  bool contact = true;             // in stance now
  double phase = 0.0;              // progress through the current swing or stance, [0, 1];
                                   // 0 for a stance with no planned lift-off (e.g. stand)
  std::vector<Interval> contacts;  // stance intervals within [time, time + horizon], clipped
};

// The schedule at one instant; maps onto formats/frame.fbs ContactSchedule (support polygons
// themselves come from SupportPolygons, which adds the foot positions).
struct ContactSchedule {
  std::string_view gait;  // name of the running gait (points into the scheduler's gait list)
  double time = 0.0;      // s
  double cycle_time = 0.0;
  double phase = 0.0;    // gait phase now, [0, 1)
  double horizon = 0.0;  // s
  std::vector<LegSchedule> legs;
  // Support phases over [time, time + horizon]: consecutive intervals during which the set of
  // stance legs is constant. stance(leg, k) says which stance leg `leg` is in during phase k:
  // -1 in the air, 0 the stance it is in now, m >= 1 the stance after its m-th touch-down from now
  // (so the caller knows whether the foot is where it stands now or on a planned foothold).
  int support_count = 0;
  std::vector<Interval> support_intervals;  // first support_count entries are valid
  Eigen::MatrixXi stance;                   // legs x capacity, first support_count columns valid
};

// Longest planning horizon a tool accepts (footholds' horizon, the span of a ContactSchedule
// com-plan plans over): com-plan's work grows with it (one 20 s support phase: 2.3 s and
// 352 MB per plan), and the thesis plans about one gait cycle ahead.
inline constexpr double kMaxHorizon = 4.0;  // s

class GaitScheduler {
 public:
  // All gaits must have the same leg count; `initial_gait` names the gait running from
  // start_time (its cycle starts there). horizon (s) > 0 is the planning horizon of update().
  // Throws std::invalid_argument on an empty list, mismatched leg counts, an unknown initial
  // gait or a non-positive horizon. All storage is sized here: update() allocates nothing.
  GaitScheduler(std::vector<GaitPattern> gaits, std::string_view initial_gait, double start_time,
                double horizon);

  int legCount() const { return legs_; }
  double horizon() const { return horizon_; }
  const std::vector<GaitPattern>& gaits() const { return gaits_; }
  // Index of the gait called `name` in gaits(), or -1.
  int gaitIndex(std::string_view name) const;

  // Asks for a gait; it starts at the first cycle boundary of the running gait after `now`.
  // Requesting the running gait cancels a pending switch; a new request replaces a pending one.
  // Returns false (and changes nothing) when no gait has that name.
  bool requestGait(std::string_view name, double now);
  // When the pending switch happens (s), NaN when none is pending.
  double switchTime() const;

  // Advances to `now` (must not decrease) and fills the schedule over [now, now + horizon].
  const ContactSchedule& update(double now);
  // The schedule of the last update().
  const ContactSchedule& schedule() const { return schedule_; }

  // Queries about any time from the last update() on (earlier times may already be forgotten).
  const GaitPattern& gaitAt(double t) const;
  double phaseAt(double t) const;  // gait phase at t, [0, 1)
  bool inContact(int leg, double t) const;
  // The swing in the air at t, else the first one starting after t (looking up to
  // horizon + two cycles ahead); invalid when there is none (a standing leg).
  SwingTiming currentOrNextSwing(int leg, double t) const;
  // The stance that follows a touch-down at `touchdown` lasts until the returned lift-off time
  // (NaN when the leg does not lift off again within the look-ahead).
  double nextLiftoff(int leg, double after) const;

 private:
  struct Segment {
    int gait = 0;
    double start = 0.0;         // s, first cycle starts here
    std::vector<double> carry;  // per leg: touch-down time of the last swing before this
                                // segment that is still counted (-inf: none)
  };

  // Calls f(liftoff, touchdown) for each swing of `leg` with touchdown > t_from and
  // liftoff < t_to, in time order; stops early when f returns false.
  template <class F>
  void forEachSwing(int leg, double t_from, double t_to, F&& f) const;
  // Segment running at t (the last one starting at or before t).
  int segmentAt(double t) const;
  // End (s) of segment s: the next segment's start, or +inf.
  double segmentEnd(std::size_t s) const;
  // Per-leg carry of a segment that would start at `start` after the existing ones.
  void computeCarry(double start, std::vector<double>& carry) const;
  void dropForgottenSegments(double now);

  std::vector<GaitPattern> gaits_;
  int legs_ = 0;
  double horizon_ = 0.0;
  double start_time_ = 0.0;
  double look_ahead_ = 0.0;  // horizon + two of the longest cycles
  double now_ = -std::numeric_limits<double>::infinity();
  std::vector<Segment> segments_;  // in time order; the last may be a pending switch
  bool pending_ = false;
  ContactSchedule schedule_;
  // Scratch of update(), sized at construction.
  std::vector<double> events_;    // lift-offs and touch-downs within the horizon
  Eigen::MatrixXd swings_;        // legs x capacity: lift-off times of the swings in the horizon
  Eigen::MatrixXd swing_ends_;    // their touch-down times
  std::vector<int> swing_count_;  // per leg
};

}  // namespace stride::gait
