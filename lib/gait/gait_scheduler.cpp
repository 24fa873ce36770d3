#include "stride/gait/gait_scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::gait {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Two instants closer than this are the same event (s); far below any tick period.
constexpr double kTimeEps = 1e-9;

}  // namespace

GaitScheduler::GaitScheduler(std::vector<GaitPattern> gaits, std::string_view initial_gait,
                             double start_time, double horizon)
    : gaits_(std::move(gaits)), horizon_(horizon), start_time_(start_time) {
  if (gaits_.empty()) throw std::invalid_argument("GaitScheduler: no gaits");
  if (!(horizon > 0.0) || !std::isfinite(horizon)) {
    throw std::invalid_argument("GaitScheduler: horizon must be positive");
  }
  if (!std::isfinite(start_time))
    throw std::invalid_argument("GaitScheduler: start time not finite");
  legs_ = gaits_.front().legCount();
  double longest = 0.0, shortest = kInf;
  for (const GaitPattern& gait : gaits_) {
    gait.validate();
    if (gait.legCount() != legs_) {
      throw std::invalid_argument("GaitScheduler: gait '" + gait.name + "' has " +
                                  std::to_string(gait.legCount()) + " legs, '" +
                                  gaits_.front().name + "' has " + std::to_string(legs_));
    }
    longest = std::max(longest, gait.cycle_time);
    shortest = std::min(shortest, gait.cycle_time);
  }
  const int initial = gaitIndex(initial_gait);
  if (initial < 0) {
    throw std::invalid_argument("GaitScheduler: unknown gait '" + std::string(initial_gait) + "'");
  }
  look_ahead_ = horizon_ + 2.0 * longest;

  segments_.reserve(4);
  segments_.push_back(Segment{initial, start_time, std::vector<double>(legs_, -kInf)});

  // At most one swing per leg and cycle of the shortest gait, plus the swing carried over a
  // switch and the ones cut by the window's ends.
  const int per_leg = static_cast<int>(std::ceil(horizon_ / shortest)) + 4;
  schedule_.legs.resize(legs_);
  for (LegSchedule& leg : schedule_.legs) leg.contacts.reserve(per_leg + 1);
  schedule_.support_intervals.resize(2 * per_leg * legs_ + 1);
  schedule_.stance.resize(legs_, 2 * per_leg * legs_ + 1);
  events_.reserve(2 * per_leg * legs_);
  swings_.resize(legs_, per_leg);
  swing_ends_.resize(legs_, per_leg);
  swing_count_.assign(legs_, 0);
}

int GaitScheduler::gaitIndex(std::string_view name) const {
  for (std::size_t i = 0; i < gaits_.size(); ++i) {
    if (gaits_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

double GaitScheduler::segmentEnd(std::size_t s) const {
  return s + 1 < segments_.size() ? segments_[s + 1].start : kInf;
}

int GaitScheduler::segmentAt(double t) const {
  int found = 0;
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    if (segments_[s].start <= t) found = static_cast<int>(s);
  }
  return found;
}

template <class F>
void GaitScheduler::forEachSwing(int leg, double t_from, double t_to, F&& f) const {
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const Segment& segment = segments_[s];
    const GaitPattern& gait = gaits_[segment.gait];
    const LegPhases& phases = gait.legs[leg];
    if (!phases.swings) continue;
    const double S = segment.start, E = segmentEnd(s), T = gait.cycle_time;
    const double lo = phases.liftoff, sw = gait.swingFraction(leg);
    // Swing k of the segment lifts off at S + (k + lo) T for k >= 0 (a swing that would have
    // lifted off before the segment started is skipped: switching rule). Start at the first
    // k whose swing may still be in the air at t_from.
    double k = std::max(0.0, std::floor((t_from - S) / T - lo - sw));
    for (;; k += 1.0) {
      const double liftoff = S + (k + lo) * T;
      if (liftoff >= E || liftoff >= t_to) break;
      const double touchdown = liftoff + sw * T;
      if (touchdown <= t_from) continue;
      // Switching rule: a new swing may not start before the leg's old swing has landed.
      if (liftoff <= segment.carry[leg] + kTimeEps) continue;
      if (!f(liftoff, touchdown)) return;
    }
  }
}

void GaitScheduler::computeCarry(double start, std::vector<double>& carry) const {
  const Segment& previous = segments_.back();
  const GaitPattern& gait = gaits_[previous.gait];
  carry = previous.carry;
  for (int leg = 0; leg < legs_; ++leg) {
    const LegPhases& phases = gait.legs[leg];
    if (!phases.swings) continue;
    const double S = previous.start, T = gait.cycle_time, lo = phases.liftoff;
    // Last swing of the previous segment that lifts off before `start`.
    double k = std::ceil((start - S) / T - lo) - 1.0;
    while (S + (k + 1.0 + lo) * T < start) k += 1.0;
    while (k >= 0.0 && S + (k + lo) * T >= start) k -= 1.0;
    if (k < 0.0) continue;
    const double liftoff = S + (k + lo) * T;
    // Skipped swings (by the previous segment's own carry) do not advance it.
    if (liftoff > previous.carry[leg] + kTimeEps) {
      carry[leg] = std::max(carry[leg], liftoff + gait.swingFraction(leg) * T);
    }
  }
}

bool GaitScheduler::requestGait(std::string_view name, double now) {
  const int index = gaitIndex(name);
  if (index < 0) return false;
  if (pending_) {
    segments_.pop_back();
    pending_ = false;
  }
  const Segment& running = segments_[segmentAt(now)];
  if (running.gait == index) return true;
  // The first cycle boundary of the running gait strictly after now, written with the same
  // expression as the swings' lift-off times (S + k T), so the boundary and a swing at phase 0
  // of that cycle are the same double.
  const double T = gaits_[running.gait].cycle_time;
  double k = std::floor((now - running.start) / T) + 1.0;
  while (running.start + (k - 1.0) * T > now) k -= 1.0;
  while (running.start + k * T <= now) k += 1.0;
  const double boundary = running.start + k * T;
  Segment next{index, boundary, {}};
  computeCarry(boundary, next.carry);
  segments_.push_back(std::move(next));
  pending_ = true;
  return true;
}

double GaitScheduler::switchTime() const {
  return pending_ ? segments_.back().start : kNaN;
}

void GaitScheduler::dropForgottenSegments(double now) {
  // Segment 0 is forgotten once it no longer runs and every swing it started has landed (each
  // lands within one of its cycles after the segment's end). Its effect on later segments lives
  // on in their carry.
  while (segments_.size() >= 2 && segments_[1].start <= now &&
         segments_[1].start + gaits_[segments_[0].gait].cycle_time <= now) {
    segments_.erase(segments_.begin());
  }
}

const GaitPattern& GaitScheduler::gaitAt(double t) const {
  return gaits_[segments_[segmentAt(t)].gait];
}

double GaitScheduler::phaseAt(double t) const {
  const Segment& segment = segments_[segmentAt(t)];
  const double cycles = (t - segment.start) / gaits_[segment.gait].cycle_time;
  const double phase = cycles - std::floor(cycles);
  return phase >= 1.0 ? 0.0 : phase;
}

bool GaitScheduler::inContact(int leg, double t) const {
  // Events within kTimeEps of t count as happened: a tick whose time rounds just before a
  // touch-down is already in stance (the tick times and the event times are computed
  // differently and may differ by an ulp).
  const double at = t + kTimeEps;
  bool in_air = false;
  forEachSwing(leg, at, std::nextafter(at, kInf), [&](double liftoff, double) {
    in_air = liftoff <= at;
    return false;
  });
  return !in_air;
}

SwingTiming GaitScheduler::currentOrNextSwing(int leg, double t) const {
  SwingTiming swing;
  forEachSwing(leg, t + kTimeEps, t + look_ahead_, [&](double liftoff, double touchdown) {
    swing.liftoff = liftoff;
    swing.touchdown = touchdown;
    return false;
  });
  return swing;
}

double GaitScheduler::nextLiftoff(int leg, double after) const {
  double next = kNaN;
  forEachSwing(leg, after, after + look_ahead_, [&](double liftoff, double) {
    if (liftoff < after - kTimeEps) return true;
    next = liftoff;
    return false;
  });
  return next;
}

const ContactSchedule& GaitScheduler::update(double now) {
  if (!(now >= now_)) throw std::invalid_argument("GaitScheduler::update: time went backwards");
  now_ = now;
  if (pending_ && segments_.back().start <= now) pending_ = false;
  dropForgottenSegments(now);

  const Segment& running = segments_[segmentAt(now)];
  const GaitPattern& gait = gaits_[running.gait];
  const double end = now + horizon_;
  schedule_.gait = gait.name;
  schedule_.time = now;
  schedule_.cycle_time = gait.cycle_time;
  schedule_.phase = phaseAt(now);
  schedule_.horizon = horizon_;

  events_.clear();
  const double at = now + kTimeEps;  // events this close to now have happened (see inContact)
  const int capacity = static_cast<int>(swings_.cols());
  for (int leg = 0; leg < legs_; ++leg) {
    LegSchedule& out = schedule_.legs[leg];
    out.contacts.clear();
    double cursor = now;  // end of what has been covered by stance intervals or swings
    double previous_touchdown = -kInf, next_liftoff = kNaN;
    SwingTiming current;
    int& count = swing_count_[leg];
    count = 0;
    forEachSwing(leg, now - gait.cycle_time, now + look_ahead_, [&](double a, double b) {
      if (b <= at) {
        previous_touchdown = b;
        return true;
      }
      if (a <= at) {
        current = SwingTiming{a, b};
      } else if (std::isnan(next_liftoff)) {
        next_liftoff = a;
      }
      if (a < end) {
        // A stance ending within kTimeEps of now has ended (the leg is in the air, see
        // inContact): no sliver interval for it.
        if (a - cursor > kTimeEps) out.contacts.push_back(Interval{cursor, a});
        cursor = std::max(cursor, b);
        if (count < capacity) {
          if (a > at) events_.push_back(a);
          if (b < end) events_.push_back(b);
          swings_(leg, count) = a;
          swing_ends_(leg, count) = b;
          ++count;
        }
      }
      return a < end || std::isnan(next_liftoff);
    });
    if (end - cursor > kTimeEps) out.contacts.push_back(Interval{cursor, end});

    if (current.valid()) {
      out.contact = false;
      // A lift-off up to kTimeEps after now has happened: phase 0, not a rounding below it.
      out.phase = std::clamp((now - current.liftoff) / current.duration(), 0.0, 1.0);
    } else {
      out.contact = true;
      double stance_start = previous_touchdown;
      if (!std::isfinite(stance_start)) stance_start = std::max(running.carry[leg], start_time_);
      stance_start = std::min(stance_start, now);
      out.phase = std::isnan(next_liftoff) || next_liftoff <= stance_start
                      ? 0.0
                      : (now - stance_start) / (next_liftoff - stance_start);
    }
  }

  // Support phases: the intervals between consecutive lift-offs and touch-downs of any leg.
  std::sort(events_.begin(), events_.end());
  int phases = 0;
  double from = now;
  auto close_phase = [&](double to) {
    if (to - from <= kTimeEps) return;
    const double mid = 0.5 * (from + to);
    schedule_.support_intervals[phases] = Interval{from, to};
    for (int leg = 0; leg < legs_; ++leg) {
      int touchdowns = 0;
      bool in_air = false;
      for (int j = 0; j < swing_count_[leg]; ++j) {
        if (swings_(leg, j) <= mid && mid < swing_ends_(leg, j)) in_air = true;
        if (swing_ends_(leg, j) <= mid) ++touchdowns;
      }
      schedule_.stance(leg, phases) = in_air ? -1 : touchdowns;
    }
    ++phases;
    from = to;
  };
  for (double event : events_) close_phase(event);
  close_phase(end);
  schedule_.support_count = phases;
  return schedule_;
}

}  // namespace stride::gait
