// The contact schedule: each shipped gait, run by the scheduler, has the duty factors and phase
// offsets documented in lib/gait/README.md (reference: the README's table, measured on the
// scheduler's timeline); gait switches happen at a cycle boundary of the running gait and never
// cut or start a swing midway (invariant checked by dense sampling over every pair of gaits);
// the horizon's contact intervals and support phases agree with point queries.
#include "stride/gait/gait_scheduler.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gait_test_util.hpp"

namespace stride::gait {
namespace {

double fractionalPart(double x) {
  return x - std::floor(x);
}
// Distance between two phases on the unit circle.
double phaseDistance(double a, double b) {
  const double d = fractionalPart(a - b);
  return std::min(d, 1.0 - d);
}

TEST(GaitScheduler, EveryGaitHasItsDocumentedDutyFactorsAndOffsets) {
  for (const test::DocumentedGait& doc : test::documentedGaits()) {
    SCOPED_TRACE(doc.name);
    const double t0 = 0.37;  // an arbitrary start: phases are relative to it
    GaitScheduler scheduler(test::loadShippedGaits(), doc.name, t0, 1.0);
    const double T = doc.cycle_time;
    // Cycles 2 to 4 (the first cycle skips swings that would have started before t0).
    const double from = t0 + T, to = t0 + 4.0 * T;
    constexpr int kSamples = 24000;
    std::vector<int> in_contact(4, 0);
    for (int j = 0; j < kSamples; ++j) {
      const double t = from + (to - from) * (j + 0.5) / kSamples;
      if (j % 97 == 0) scheduler.update(t);  // a tick now and then, time only moves forward
      for (int leg = 0; leg < 4; ++leg) in_contact[leg] += scheduler.inContact(leg, t) ? 1 : 0;
    }
    for (int leg = 0; leg < 4; ++leg) {
      SCOPED_TRACE(leg);
      // Sampled duty factor: exact up to the sample spacing at the two events per cycle.
      EXPECT_NEAR(static_cast<double>(in_contact[leg]) / kSamples, doc.duty_factor, 6.0 / kSamples);

      const SwingTiming swing = scheduler.currentOrNextSwing(leg, to);
      if (std::isnan(doc.liftoff[leg])) {
        EXPECT_FALSE(swing.valid());
        continue;
      }
      ASSERT_TRUE(swing.valid());
      EXPECT_LT(phaseDistance((swing.liftoff - t0) / T, doc.liftoff[leg]), 1e-9);
      EXPECT_NEAR(swing.duration(), (1.0 - doc.duty_factor) * T, 1e-9);
      // The stance after it lasts the rest of the cycle.
      EXPECT_NEAR(scheduler.nextLiftoff(leg, swing.touchdown) - swing.touchdown,
                  doc.duty_factor * T, 1e-9);
    }
  }
}

TEST(GaitScheduler, FlyingTrotHasFullFlightPhases) {
  // Reference: the file's phases; flight where both diagonal swings overlap, [0, 0.1) and
  // [0.5, 0.6) of the cycle.
  GaitScheduler scheduler(test::loadShippedGaits(), "flying_trot", 0.0, 1.0);
  const double T = 0.6;
  scheduler.update(T);
  for (double phase : {0.02, 0.08, 0.52, 0.58}) {
    const double t = T + phase * T;
    for (int leg = 0; leg < 4; ++leg) EXPECT_FALSE(scheduler.inContact(leg, t)) << phase;
  }
  for (double phase : {0.12, 0.45, 0.62, 0.95}) {
    int stance = 0;
    for (int leg = 0; leg < 4; ++leg) stance += scheduler.inContact(leg, T + phase * T) ? 1 : 0;
    EXPECT_EQ(stance, 2) << phase;
  }
  // The schedule's support phases over one cycle show the flights as empty supports.
  const ContactSchedule& schedule = scheduler.update(T + 0.01 * T);
  int flights = 0;
  for (int k = 0; k < schedule.support_count; ++k) {
    bool any = false;
    for (int leg = 0; leg < 4; ++leg) any = any || schedule.stance(leg, k) >= 0;
    if (!any && schedule.support_intervals[k].start > schedule.time) {  // not cut by `now`
      ++flights;
      EXPECT_NEAR(schedule.support_intervals[k].end - schedule.support_intervals[k].start, 0.1 * T,
                  1e-9);
    }
  }
  EXPECT_GE(flights, 2);
}

// Densely sampled contact states around a switch from `from` to `to`.
struct SwitchTrace {
  double requested = 0.0;
  double boundary = 0.0;
  double dt = 0.0;
  std::vector<double> times;
  std::vector<std::vector<bool>> contact;  // [leg][sample]
};

SwitchTrace traceSwitch(const std::string& from, const std::string& to, double fraction) {
  const std::vector<GaitPattern> gaits = test::loadShippedGaits();
  GaitScheduler scheduler(gaits, from, 0.0, 1.0);
  const double T_from = scheduler.gaits()[scheduler.gaitIndex(from)].cycle_time;
  const double T_to = scheduler.gaits()[scheduler.gaitIndex(to)].cycle_time;
  SwitchTrace trace;
  trace.requested = (2.0 + fraction) * T_from;
  trace.dt = 1e-3;
  scheduler.update(trace.requested);
  EXPECT_TRUE(scheduler.requestGait(to, trace.requested));
  trace.boundary = scheduler.switchTime();
  if (from == to) {
    EXPECT_TRUE(std::isnan(trace.boundary));
  }
  trace.contact.resize(4);
  const double end = trace.requested + 2.0 * T_from + 3.0 * T_to;
  for (double t = trace.requested; t < end; t += trace.dt) {
    const ContactSchedule& schedule = scheduler.update(t);  // one tick per sample
    trace.times.push_back(t);
    for (int leg = 0; leg < 4; ++leg) trace.contact[leg].push_back(schedule.legs[leg].contact);
  }
  return trace;
}

TEST(GaitScheduler, SwitchesAtACycleBoundaryWithoutCuttingASwing) {
  const std::vector<GaitPattern> gaits = test::loadShippedGaits();
  for (const GaitPattern& a : gaits) {
    for (const GaitPattern& b : gaits) {
      SCOPED_TRACE(a.name + " -> " + b.name);
      const SwitchTrace trace = traceSwitch(a.name, b.name, 0.37);
      if (a.name == b.name) continue;
      // The switch happens at the first cycle boundary of the old gait after the request.
      EXPECT_NEAR(trace.boundary, 3.0 * a.cycle_time, 1e-12);
      for (int leg = 0; leg < 4; ++leg) {
        SCOPED_TRACE(leg);
        const std::vector<bool>& c = trace.contact[leg];
        // Every complete swing in the trace is a whole swing of the old or of the new gait.
        const double swing_a = a.swingFraction(leg) * a.cycle_time;
        const double swing_b = b.swingFraction(leg) * b.cycle_time;
        std::size_t j = 0;
        while (j < c.size() && !c[j]) ++j;  // skip a swing already in the air at the request
        while (j < c.size()) {
          while (j < c.size() && c[j]) ++j;
          const std::size_t lift = j;
          while (j < c.size() && !c[j]) ++j;
          if (j >= c.size()) break;  // cut by the end of the trace
          const double duration = (j - lift) * trace.dt;
          const bool whole_a = a.legs[leg].swings && std::abs(duration - swing_a) <= 2 * trace.dt;
          const bool whole_b = b.legs[leg].swings && std::abs(duration - swing_b) <= 2 * trace.dt;
          EXPECT_TRUE(whole_a || whole_b)
              << "swing of " << duration << " s at t = " << trace.times[lift];
        }
        // No jump at the boundary: the contact state changes there only if one of the two
        // gaits puts an event of this leg on its cycle boundary.
        std::size_t k = 0;
        while (k + 1 < trace.times.size() && trace.times[k + 1] < trace.boundary) ++k;
        const bool before = c[k], after = c[k + 2];
        if (before != after) {
          const bool a_lands = a.legs[leg].swings && a.legs[leg].touchdown == 0.0;
          const bool b_lifts = b.legs[leg].swings && b.legs[leg].liftoff == 0.0;
          EXPECT_TRUE(a_lands || b_lifts) << "contact jumps at the switch";
        }
        // From one new cycle after the switch on, the leg follows the new gait exactly.
        for (std::size_t s = 0; s < c.size(); ++s) {
          const double since = trace.times[s] - trace.boundary;
          if (since < b.cycle_time + 1e-6) continue;
          const double phase = since / b.cycle_time;
          // Away from events (sample spacing), the state is the pattern's.
          bool near_event = false;
          if (b.legs[leg].swings) {
            near_event = phaseDistance(phase, b.legs[leg].liftoff) * b.cycle_time < 1e-6 ||
                         phaseDistance(phase, b.legs[leg].touchdown) * b.cycle_time < 1e-6;
          }
          if (!near_event) {
            ASSERT_EQ(c[s], b.inContactAtPhase(leg, phase)) << "t = " << since;
          }
        }
      }
    }
  }
}

TEST(GaitScheduler, RequestsReplaceCancelAndRejectUnknownGaits) {
  // Reference: the documented request rules.
  GaitScheduler scheduler(test::loadShippedGaits(), "stand", 0.0, 1.0);
  scheduler.update(0.2);
  EXPECT_FALSE(scheduler.requestGait("gallop", 0.2));
  EXPECT_TRUE(std::isnan(scheduler.switchTime()));
  EXPECT_TRUE(scheduler.requestGait("trot", 0.2));
  EXPECT_DOUBLE_EQ(scheduler.switchTime(), 0.5);    // stand's cycle is 0.5 s
  EXPECT_TRUE(scheduler.requestGait("pace", 0.3));  // replaces the pending trot
  EXPECT_DOUBLE_EQ(scheduler.switchTime(), 0.5);
  EXPECT_TRUE(scheduler.requestGait("stand", 0.3));  // the running gait: cancels
  EXPECT_TRUE(std::isnan(scheduler.switchTime()));
  EXPECT_TRUE(scheduler.requestGait("trot", 0.4));
  EXPECT_EQ(scheduler.update(0.49).gait, "stand");
  EXPECT_EQ(scheduler.update(0.5).gait, "trot");
  EXPECT_TRUE(std::isnan(scheduler.switchTime()));
  EXPECT_DOUBLE_EQ(scheduler.schedule().phase, 0.0);
  EXPECT_THROW(scheduler.update(0.4), std::invalid_argument);
}

TEST(GaitScheduler, HorizonIntervalsAndSupportPhasesAgreeWithPointQueries) {
  // Invariant: the stance intervals and the support phases of update() say the same as
  // inContact() at every instant of the horizon, for every gait and a switch in the horizon.
  for (const std::string& name : test::shippedGaitNames()) {
    SCOPED_TRACE(name);
    GaitScheduler scheduler(test::loadShippedGaits(), name, 0.0, 1.3);
    scheduler.update(1.0);
    scheduler.requestGait(name == "trot" ? "static_walk" : "trot", 1.0);
    for (double now = 1.05; now < 4.0; now += 0.173) {
      const ContactSchedule& schedule = scheduler.update(now);
      EXPECT_NEAR(schedule.horizon, 1.3, 0.0);
      for (int k = 0; k < 400; ++k) {
        const double t = now + 1.3 * (k + 0.5) / 400;
        int phase = -1;
        for (int p = 0; p < schedule.support_count; ++p) {
          if (schedule.support_intervals[p].start <= t && t < schedule.support_intervals[p].end) {
            phase = p;
          }
        }
        ASSERT_GE(phase, 0) << "t = " << t << " in no support phase";
        for (int leg = 0; leg < 4; ++leg) {
          const bool contact = scheduler.inContact(leg, t);
          bool in_interval = false;
          for (const Interval& interval : schedule.legs[leg].contacts) {
            in_interval = in_interval || (interval.start <= t && t < interval.end);
          }
          ASSERT_EQ(in_interval, contact) << "leg " << leg << " t = " << t;
          ASSERT_EQ(schedule.stance(leg, phase) >= 0, contact) << "leg " << leg << " t = " << t;
        }
      }
      // Phase bookkeeping: contact now and the current swing's progress.
      for (int leg = 0; leg < 4; ++leg) {
        const LegSchedule& out = schedule.legs[leg];
        EXPECT_EQ(out.contact, scheduler.inContact(leg, now));
        EXPECT_GE(out.phase, 0.0);
        EXPECT_LE(out.phase, 1.0);
        if (!out.contact) {
          const SwingTiming swing = scheduler.currentOrNextSwing(leg, now);
          EXPECT_NEAR(out.phase, (now - swing.liftoff) / swing.duration(), 1e-12);
        }
      }
    }
  }
}

TEST(GaitScheduler, StancePhaseAndTouchdownCounts) {
  // Trot from t = 0 (reference: the trot file): LF swings [0, 0.4), stands [0.4, 0.8).
  GaitScheduler scheduler(test::loadShippedGaits(), "trot", 0.0, 0.8);
  const ContactSchedule& schedule = scheduler.update(0.6);
  EXPECT_TRUE(schedule.legs[0].contact);
  EXPECT_NEAR(schedule.legs[0].phase, 0.5, 1e-12);
  EXPECT_FALSE(schedule.legs[1].contact);  // RF swings [0.4, 0.8)
  EXPECT_NEAR(schedule.legs[1].phase, 0.5, 1e-12);
  EXPECT_NEAR(schedule.phase, 0.75, 1e-12);
  // Support phases over [0.6, 1.4): [0.6, 0.8) LF+RH where they stand now, [0.8, 1.2) RF+LH
  // after their touch-down, [1.2, 1.4) LF+RH after theirs.
  ASSERT_EQ(schedule.support_count, 3);
  const Eigen::Matrix<int, 4, 3> expected = (Eigen::Matrix<int, 4, 3>() << 0, -1, 1,  //
                                             -1, 1, -1,                               //
                                             -1, 1, -1,                               //
                                             0, -1, 1)
                                                .finished();
  EXPECT_EQ(Eigen::MatrixXi(schedule.stance.leftCols(3)), Eigen::MatrixXi(expected));
  EXPECT_NEAR(schedule.support_intervals[1].start, 0.8, 1e-12);
  EXPECT_NEAR(schedule.support_intervals[1].end, 1.2, 1e-12);
  // Stance intervals clipped to the horizon.
  ASSERT_EQ(schedule.legs[0].contacts.size(), 2u);
  EXPECT_NEAR(schedule.legs[0].contacts[0].start, 0.6, 1e-12);
  EXPECT_NEAR(schedule.legs[0].contacts[0].end, 0.8, 1e-12);
  EXPECT_NEAR(schedule.legs[0].contacts[1].start, 1.2, 1e-12);
  EXPECT_NEAR(schedule.legs[0].contacts[1].end, 1.4, 1e-12);
}

TEST(GaitScheduler, ATickOnAPhaseBoundaryListsNoStanceThatHasEnded) {
  // A tick whose stamp (seq / rate) and a lift-off time (S + (k + lo) T) are the same instant
  // computed two ways may differ by an ulp: at 1720 / 400 = 4.3 the trot started at 1.5 lifts RF
  // and LH off at 1.5 + 3.5 * 0.8 = 4.300000000000001. The leg is already in the air then
  // (inContact counts events within 1e-9 as happened), so its stance must not be listed as a
  // sliver [4.3, 4.300000000000001): consumers count a leg's stances from its intervals (com-plan
  // took the next stance for the one after, a whole stride ahead) and its phase must not be
  // negative.
  GaitScheduler scheduler(test::loadShippedGaits(), "trot", 1.5, 1.0);
  int boundaries = 0;
  for (int seq = 600; seq <= 4000; ++seq) {
    const double now = seq / 400.0;
    const ContactSchedule& schedule = scheduler.update(now);
    for (int leg = 0; leg < 4; ++leg) {
      SCOPED_TRACE("leg " + std::to_string(leg) + " now " + std::to_string(now));
      const LegSchedule& out = schedule.legs[leg];
      EXPECT_EQ(out.contact, scheduler.inContact(leg, now));
      EXPECT_GE(out.phase, 0.0);
      EXPECT_LE(out.phase, 1.0);
      for (const Interval& interval : out.contacts) {
        EXPECT_GT(interval.end - interval.start, 1e-9);
      }
      if (!out.contact && !out.contacts.empty()) {
        EXPECT_GT(out.contacts.front().start, now + 1e-9);
      }
      if (!out.contact && out.phase < 1e-6) ++boundaries;
    }
  }
  EXPECT_GT(boundaries, 0);  // the loop did hit lift-offs on a tick
}

}  // namespace
}  // namespace stride::gait
