#include "stride/foothold/foothold_planner.hpp"

#include <cmath>
#include <stdexcept>

namespace stride::foothold {

namespace {

int legCountOf(const std::vector<gait::GaitPattern>& gaits) {
  if (gaits.empty()) throw std::invalid_argument("FootholdPlanner: no gaits");
  return gaits.front().legCount();
}

// Upper bound on support phases over the horizon (two events per swing, a swing per cycle of
// the shortest gait, plus the ones cut by the window).
int maxSupportPhases(const std::vector<gait::GaitPattern>& gaits, double horizon) {
  double shortest = gaits.front().cycle_time;
  for (const gait::GaitPattern& g : gaits) shortest = std::min(shortest, g.cycle_time);
  const int per_leg = static_cast<int>(std::ceil(horizon / shortest)) + 4;
  return 2 * per_leg * legCountOf(gaits) + 1;
}

}  // namespace

void PlannerInput::resize(int legs) {
  p_w_hip = Matrix3X::Zero(3, legs);
  p_w_foot = Matrix3X::Zero(3, legs);
  foot_radius = Eigen::VectorXd::Zero(legs);
  foot_contact.resize(0);
}

FootholdPlanner::FootholdPlanner(std::vector<gait::GaitPattern> gaits, const PlannerConfig& config,
                                 double start_time)
    : legs_(legCountOf(gaits)),
      scheduler_(gaits, config.initial_gait, start_time, config.horizon),
      generator_(legs_, config.footholds),
      support_(legs_, maxSupportPhases(gaits, config.horizon)),
      swing_planner_(config.swing) {
  foothold_input_.resize(legs_);
  footholds_ = Matrix3X::Zero(3, legs_);
  swings_.resize(legs_);
}

void FootholdPlanner::tick(const PlannerInput& input, const TerrainMap* map) {
  if (input.p_w_hip.cols() != legs_ || input.p_w_foot.cols() != legs_ ||
      (input.foot_contact.size() != 0 && input.foot_contact.size() != legs_)) {
    throw std::invalid_argument("FootholdPlanner::tick: inputs must have one column per leg");
  }
  const double now = input.time;
  const gait::ContactSchedule& schedule = scheduler_.update(now);

  FootholdInput& in = foothold_input_;
  in.time = now;
  in.p_w_base = input.p_w_base;
  in.w_q_b = input.w_q_b;
  in.v_w_base = input.v_w_base;
  in.command = input.command;
  in.p_w_hip = input.p_w_hip;
  in.p_w_foot = input.p_w_foot;
  for (int leg = 0; leg < legs_; ++leg) {
    const bool measured = input.foot_contact.size() == 0 || input.foot_contact(leg);
    in.contact(leg) = schedule.legs[leg].contact && measured;
    // The swing in the air or the next one: its touch-down time, and the stance after it
    // (which sets the feed-forward scale, Eq. 3.1). A leg with no swing planned (stand)
    // reports the tick's time and no feed-forward.
    const gait::SwingTiming swing = scheduler_.currentOrNextSwing(leg, now);
    if (swing.valid()) {
      in.touchdown_time(leg) = swing.touchdown;
      const double next = scheduler_.nextLiftoff(leg, swing.touchdown);
      in.stance_duration(leg) = std::isnan(next) ? 0.0 : next - swing.touchdown;
    } else {
      in.touchdown_time(leg) = now;
      in.stance_duration(leg) = 0.0;
    }
  }
  const FootholdResult& result = generator_.compute(in, map);

  for (int leg = 0; leg < legs_; ++leg) footholds_.col(leg) = result.legs[leg].optimized;
  support_.compute(schedule, generator_.lastStance(), footholds_);

  // Swing trajectories of the legs in the air, from where they lifted off to their foothold.
  swing_count_ = 0;
  const bool use_map = generator_.params().use_terrain && map != nullptr && map->hasElevation();
  for (int leg = 0; leg < legs_; ++leg) {
    if (schedule.legs[leg].contact) continue;
    const gait::SwingTiming swing = scheduler_.currentOrNextSwing(leg, now);
    if (!swing.valid()) continue;
    const Vector3 liftoff = generator_.lastStance().col(leg);
    const Vector3 liftoff_normal = generator_.normalAt(liftoff.head<2>(), map);
    const LegFoothold& target = result.legs[leg];
    SwingTrajectory& out = swings_[swing_count_];
    const double radius = leg < input.foot_radius.size() ? input.foot_radius(leg) : 0.0;
    if (use_map) {
      const LayerView elevation(map->geometry, map->elevation);
      swing_planner_.plan(leg, swing.liftoff, liftoff, liftoff_normal, swing.touchdown,
                          target.optimized, target.normal, &elevation, out, radius);
    } else {
      swing_planner_.plan(leg, swing.liftoff, liftoff, liftoff_normal, swing.touchdown,
                          target.optimized, target.normal, nullptr, out, radius);
    }
    ++swing_count_;
  }
}

}  // namespace stride::foothold
