// The footholds binary run as a child process on streams built here for the anymal_class robot:
// on flat ground at zero velocity the optimized footholds are the default stance (the robot's
// nominal stance, computed here with lib/robot's forward kinematics), a commanded velocity moves
// the LIP footholds by Eq. 3.1's feed-forward term, an unsafe strip in score_binary is stepped
// over with the safety margin kept, each tick gets ContactSchedule, Footholds and
// SwingTrajectories with the tick's stamp and seq before its RobotState, everything else passes
// unchanged, gaits switch at the cycle boundary, and malformed input exits 65 with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "../io/stream_buffers.hpp"
#include "run_process.hpp"
#include "stride/common/grid_view.hpp"
#include "stride/common/types.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/urdf_loader.hpp"
#include "tool_contract.hpp"

namespace stride {
namespace {

using test::ProcessResult;

const std::string kSource = STRIDE_SOURCE_DIR;
const std::string kUrdf = kSource + "/examples/robots/anymal_class.urdf";
const std::string kRobotConfig = kSource + "/examples/robots/anymal_class.yaml";
const std::string kGaitDir = kSource + "/examples/gaits";
constexpr double kBaseHeight = 0.5;
constexpr double kTick = 0.0025;  // s, 400 Hz

const robot::RobotModel& model() {
  static const robot::RobotModel m = [] {
    const robot::RobotDescription d = robot::readRobotDescription(kUrdf, kRobotConfig);
    return robot::loadRobotModel(d.urdf_text, d.config_text);
  }();
  return m;
}

// Hips in W of the robot with its base at p (no rotation).
Matrix3X hips(const Vector3& p_w_base) {
  Matrix3X h(3, model().numLegs());
  for (int i = 0; i < model().numLegs(); ++i) h.col(i) = p_w_base + model().leg(i).b_p_hip;
  return h;
}

// Where the feet of the robot's nominal stance are (W, on z = 0) with its base at p, level:
// the config's nominal joint positions through lib/robot's forward kinematics.
Matrix3X nominalStance(const Vector3& p_w_base) {
  robot::KinematicsWorkspace kin(model());
  robot::computeForwardKinematics(model(), kin, robot::nominalConfiguration(model()));
  Matrix3X s(3, model().numLegs());
  for (int i = 0; i < model().numLegs(); ++i) {
    s.col(i) = p_w_base + robot::getFootPositionBase(model(), kin, i);
    s(2, i) = 0.0;
  }
  return s;
}

fb::Vec3 vec(const Vector3& v) {
  return fb::Vec3(v.x(), v.y(), v.z());
}
Vector3 vec(const fb::Vec3* v) {
  return Vector3(v->x(), v->y(), v->z());
}

// The robot standing: base at (x, 0, 0.5) moving at v_x, feet on z = 0 where its nominal
// stance puts them plus foot_dx along x, all in contact.
io::Frame state(double stamp, std::uint64_t seq, double x = 0.0, double v_x = 0.0,
                double foot_dx = 0.0, int feet = -1) {
  const Vector3 base(x, 0.0, kBaseHeight);
  const Matrix3X h = nominalStance(base);
  io::FrameBuilder b;
  std::vector<flatbuffers::Offset<fb::FootState>> foot;
  const int n = feet < 0 ? model().numLegs() : feet;
  for (int i = 0; i < n; ++i) {
    // A spherical foot resting on the flat ground: its centre is its radius above it.
    const fb::Vec3 p(h(0, i) + foot_dx, h(1, i), model().leg(i).foot_radius), f(0, 0, 50),
        nrm(0, 0, 1);
    foot.push_back(fb::CreateFootState(b.fbb(), true, &p, &f, &nrm));
  }
  const fb::Pose pose(vec(base), fb::Quat(1, 0, 0, 0));
  const fb::Twist twist(fb::Vec3(v_x, 0, 0), fb::Vec3(0, 0, 0));
  const auto feet_v = b.fbb().CreateVector(foot);
  return b.finish(fb::CreateRobotState(b.fbb(), &pose, &twist, 0, 0, 0, feet_v),
                  {stamp, seq, "simulate"});
}

io::Frame command(double stamp, std::uint64_t seq, double v_x, const char* gait = "") {
  io::FrameBuilder b;
  return b.finish(fb::CreateVelocityCommandDirect(b.fbb(), v_x, 0.0, 0.0, gait),
                  {stamp, seq, "frames"});
}

io::Frame event(double stamp, std::uint64_t seq) {
  io::FrameBuilder b;
  return b.finish(fb::CreateEventDirect(b.fbb(), fb::EventLevel::Info, "note", "pass me on"),
                  {stamp, seq, "frames"});
}

// A 3 m x 2 m map at 2 cm around the robot: flat at z = 0, all safe, normals up; cells with
// centre x in [strip_from, strip_to) unsafe; without score_binary if !score.
struct MapSpec {
  double strip_from = 10.0, strip_to = 10.0;
  double step_x = 10.0, step_height = 0.0;  // cells with centre x >= step_x at step_height
  bool score = true;
};
GridGeometry mapGeometry() {
  GridGeometry g;
  g.resolution = 0.02;
  g.nx = 150;
  g.ny = 100;
  g.origin = Position(-1.5, -1.0);
  return g;
}
io::Frame elevationMap(double stamp, std::uint64_t seq, const MapSpec& spec = {}) {
  const GridGeometry g = mapGeometry();
  const std::size_t n = std::size_t(g.nx) * g.ny;
  std::vector<float> elevation(n, 0.0f), score(n, 1.0f), nx(n, 0.0f), ny(n, 0.0f), nz(n, 1.0f);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const double x = g.centerOf(Index(ix, iy)).x();
      if (x >= spec.strip_from && x < spec.strip_to) score[ix + std::size_t(g.nx) * iy] = 0.0f;
      if (x >= spec.step_x) elevation[ix + std::size_t(g.nx) * iy] = float(spec.step_height);
    }
  }
  io::FrameBuilder b;
  std::vector<flatbuffers::Offset<fb::MapLayer>> layers;
  const auto add = [&](const char* name, const std::vector<float>& data) {
    layers.push_back(fb::CreateMapLayerDirect(b.fbb(), name, &data));
  };
  add("elevation", elevation);
  add("normal_x", nx);
  add("normal_y", ny);
  add("normal_z", nz);
  if (spec.score) add("score_binary", score);
  const fb::Vec2 origin(g.origin.x(), g.origin.y());
  const auto sorted = b.fbb().CreateVectorOfSortedTables(&layers);
  return b.finish(fb::CreateElevationMap(b.fbb(), g.resolution, g.nx, g.ny, &origin, sorted),
                  {stamp, seq, "map-score"});
}

std::string stream(const std::vector<io::Frame>& frames) {
  return test::encode(frames, io::Encoding::Binary);
}

ProcessResult footholds(std::vector<std::string> args, const std::string& input) {
  std::vector<std::string> argv = {FOOTHOLDS_BINARY, "--robot",    kUrdf,   "--robot-config",
                                   kRobotConfig,     "--gait-dir", kGaitDir};
  argv.insert(argv.end(), args.begin(), args.end());
  return test::runProcess(argv, input, std::size_t{1} << 30);
}

std::vector<io::Frame> ofType(const std::vector<io::Frame>& frames, fb::Payload type) {
  std::vector<io::Frame> out;
  for (const io::Frame& f : frames) {
    if (f.type() == type) out.push_back(f);
  }
  return out;
}

void expectOneLine(const ProcessResult& r, int status, const std::string& reason) {
  EXPECT_EQ(r.status, status) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("footholds: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

TEST(Footholds, FlatGroundZeroVelocityGivesTheDefaultStance) {
  // Terrain-aware on a flat safe map, and the baseline without a map: both the default stance.
  for (const bool with_map : {true, false}) {
    std::vector<io::Frame> in;
    if (with_map) in.push_back(elevationMap(0.0, 0));
    for (int k = 0; k < 5; ++k) in.push_back(state(k * kTick, k));
    const ProcessResult r = footholds({}, stream(in));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const auto fh = ofType(test::decode(r.out), fb::Payload::Footholds);
    ASSERT_EQ(fh.size(), 5u);
    // The default footholds (thesis 3.2: a constant offset from the projected hips) are the
    // robot's nominal stance, where its feet stand.
    const Matrix3X h = nominalStance(Vector3(0, 0, kBaseHeight));
    for (const io::Frame& f : fh) {
      const fb::Footholds& p = *f.payload<fb::Footholds>();
      EXPECT_EQ(p.terrain(), with_map);
      EXPECT_EQ(p.solve()->status(), fb::SolveStatus::Optimal);
      EXPECT_EQ(p.solve()->solver()->str(), "goldfarb-idnani");
      EXPECT_EQ(p.solve()->variables(), 8u);
      ASSERT_EQ(p.legs()->size(), 4u);
      for (int i = 0; i < 4; ++i) {
        const fb::LegFoothold* leg = p.legs()->Get(i);
        const Vector3 stance = h.col(i);
        EXPECT_LT((vec(leg->nominal()) - stance).norm(), 1e-9) << i;
        EXPECT_LT((vec(leg->lip()) - stance).norm(), 1e-9) << i;
        EXPECT_LT((vec(leg->corrected()) - stance).norm(), 1e-9) << i;
        EXPECT_LT((vec(leg->optimized()) - stance).norm(), 1e-9) << i;
        EXPECT_TRUE(std::isnan(leg->edge()->x()));
        EXPECT_FALSE(leg->step_over());
      }
    }
  }
}

TEST(Footholds, EachTickGetsItsFramesBeforeItsStateAndEverythingElsePasses) {
  const io::Frame map = elevationMap(0.0, 0);
  const io::Frame note = event(0.001, 0);
  const io::Frame cmd = command(0.0, 0, 0.0);
  std::vector<io::Frame> in = {map, cmd};
  std::vector<io::Frame> states;
  for (int k = 0; k < 4; ++k) {
    states.push_back(state(0.5 + k * kTick, 200 + k));
    if (k == 1) in.push_back(note);
    in.push_back(states.back());
  }
  const ProcessResult r = footholds({"--gait", "trot"}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  // map, cmd, then per tick: schedule, footholds, swings, state (the event before tick 1's).
  ASSERT_EQ(out.size(), 2u + 4u * 4u + 1u);
  EXPECT_EQ(test::bytesOf(out[0]), test::bytesOf(map));
  EXPECT_EQ(test::bytesOf(out[1]), test::bytesOf(cmd));
  std::size_t i = 2;
  for (int k = 0; k < 4; ++k) {
    if (k == 1) {  // read before tick 1's state, so passed on before tick 1's frames
      EXPECT_EQ(test::bytesOf(out[i++]), test::bytesOf(note));
    }
    const std::vector<fb::Payload> order = {fb::Payload::ContactSchedule, fb::Payload::Footholds,
                                            fb::Payload::SwingTrajectories};
    for (fb::Payload type : order) {
      ASSERT_EQ(out[i].type(), type) << "tick " << k;
      EXPECT_EQ(out[i].seq(), 200u + k);
      EXPECT_EQ(out[i].stamp(), 0.5 + k * kTick);
      EXPECT_EQ(out[i].source(), "footholds");
      ++i;
    }
    EXPECT_EQ(test::bytesOf(out[i++]), test::bytesOf(states[k]));
  }
  // The trot's schedule at its start: LF and RH lift off at phase 0, RF and LH stand; lines.
  const fb::ContactSchedule& s = *out[2].payload<fb::ContactSchedule>();
  EXPECT_EQ(s.gait()->str(), "trot");
  EXPECT_DOUBLE_EQ(s.cycle_time(), 0.8);
  EXPECT_DOUBLE_EQ(s.horizon(), 1.0);
  ASSERT_EQ(s.legs()->size(), 4u);
  EXPECT_FALSE(s.legs()->Get(0)->contact());
  EXPECT_TRUE(s.legs()->Get(1)->contact());
  EXPECT_TRUE(s.legs()->Get(2)->contact());
  EXPECT_FALSE(s.legs()->Get(3)->contact());
  ASSERT_GT(s.support()->size(), 2u);
  EXPECT_EQ(s.support()->Get(0)->vertices()->size(), 2u);  // RF-LH line
  EXPECT_DOUBLE_EQ(s.support()->Get(0)->interval()->start(), 0.5);
  EXPECT_NEAR(s.support()->Get(0)->interval()->end(), 0.5 + 0.4, 1e-12);
  // Two legs in the air: two swings, degree-5 splines in 3 dimensions, ending on the foothold.
  const fb::SwingTrajectories& sw = *out[4].payload<fb::SwingTrajectories>();
  ASSERT_EQ(sw.legs()->size(), 2u);
  const fb::Footholds& fh = *out[3].payload<fb::Footholds>();
  for (const fb::SwingTrajectory* t : *sw.legs()) {
    EXPECT_TRUE(t->leg() == 0 || t->leg() == 3);
    EXPECT_EQ(t->trajectory()->dimensions(), 3);
    EXPECT_EQ(t->trajectory()->degree(), 5);
    ASSERT_EQ(t->trajectory()->segments()->size(), 4u);
    EXPECT_EQ(t->trajectory()->segments()->Get(0)->coefficients()->size(), 18u);
    // The swing is the foot centre's: it arrives a radius above the (flat) foothold.
    const Vector3 centre = vec(fh.legs()->Get(t->leg())->optimized()) +
                           model().leg(t->leg()).foot_radius * Vector3::UnitZ();
    EXPECT_LT((vec(t->touchdown()) - centre).norm(), 1e-12);
    EXPECT_NEAR(t->apex_height(), 0.10, 1e-12);
  }
}

TEST(Footholds, NothingIsEmittedWithoutARobotState) {
  const std::vector<io::Frame> in = {elevationMap(0.0, 0), command(0.0, 0, 0.2), event(0.0, 0)};
  const ProcessResult r = footholds({}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, stream(in));
}

TEST(Footholds, CommandedVelocityMovesTheLipFootholdsByTheFeedForwardTerm) {
  // Eq. 3.1 with measured = desired velocity (no feedback): r_FF - r_Def = w_FF v, w_FF = 0.5 x
  // the trot's stance of 0.4 s.
  const double v = 0.3, w_ff = 0.5 * 0.4;
  const std::vector<io::Frame> in = {command(0.0, 0, v), state(0.0, 0, 0.0, v)};
  const ProcessResult r = footholds({"--no-terrain"}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto fh = ofType(test::decode(r.out), fb::Payload::Footholds);
  ASSERT_EQ(fh.size(), 1u);
  for (const fb::LegFoothold* leg : *fh[0].payload<fb::Footholds>()->legs()) {
    EXPECT_LT((vec(leg->lip()) - vec(leg->nominal()) - Vector3(w_ff * v, 0, 0)).norm(), 1e-9);
  }
}

TEST(Footholds, UnsafeStripIsSteppedOverKeepingTheMargin) {
  // The feet stand 10 cm behind their nominal stance; the cells around the front feet's nominal
  // x are unsafe, so the front legs' LIP footholds lie on the strip with the feet within d_crit
  // of it: Eq. 3.6.
  const Matrix3X h = nominalStance(Vector3(0, 0, kBaseHeight));
  const double front = h(0, 0), from = front - 0.04, to = front + 0.04, margin = 0.05;
  MapSpec spec;
  spec.strip_from = from;
  spec.strip_to = to;
  const std::vector<io::Frame> in = {elevationMap(0.0, 0, spec), state(0.0, 0, 0.0, 0.0, -0.10)};
  const ProcessResult r = footholds({}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto fh = ofType(test::decode(r.out), fb::Payload::Footholds);
  ASSERT_EQ(fh.size(), 1u);
  const fb::Footholds& p = *fh[0].payload<fb::Footholds>();
  EXPECT_TRUE(p.terrain());
  // Cell edges of the strip: cells whose centre is in [from, to).
  const double res = 0.02, lo = std::floor((from + 1.5) / res) * res - 1.5,
               hi = std::ceil((to + 1.5) / res) * res - 1.5;
  for (int i = 0; i < 4; ++i) {
    const fb::LegFoothold* leg = p.legs()->Get(i);
    const double x = leg->optimized()->x();
    EXPECT_TRUE(x <= lo - margin + 1e-9 || x >= hi + margin - 1e-9) << "leg " << i << " x " << x;
    if (i < 2) {
      EXPECT_TRUE(leg->step_over()) << i;
      EXPECT_FALSE(std::isnan(leg->edge()->x())) << i;
      EXPECT_GE(x, hi + margin - 1e-9) << i;
    }
  }
  // The baseline does not see the strip.
  const ProcessResult base = footholds({"--no-terrain"}, stream(in));
  ASSERT_EQ(base.status, 0) << base.err;
  const auto bf = ofType(test::decode(base.out), fb::Payload::Footholds);
  ASSERT_EQ(bf.size(), 1u);
  EXPECT_FALSE(bf[0].payload<fb::Footholds>()->terrain());
  EXPECT_NEAR(bf[0].payload<fb::Footholds>()->legs()->Get(0)->optimized()->x(), front, 1e-9);
}

// Position (W) of a SwingTrajectory at simulation time t, from the frame's coefficients.
Vector3 swingAt(const fb::SwingTrajectory& t, double time) {
  const auto* segments = t.trajectory()->segments();
  unsigned k = 0;
  while (k + 1 < segments->size() &&
         time > segments->Get(k)->start() + segments->Get(k)->duration())
    ++k;
  const fb::PolynomialSegment* seg = segments->Get(k);
  const double tau = std::clamp(time - seg->start(), 0.0, seg->duration());
  Vector3 p;
  for (int d = 0; d < 3; ++d) {
    double v = 0.0;
    for (int j = 0; j < 6; ++j) v = v * tau + seg->coefficients()->Get(6 * d + j);  // Horner
    p[d] = v;
  }
  return p;
}

TEST(Footholds, SwingOverAFifteenCentimetreStepClearsItByTheClearance) {
  // The feet stand 15 cm behind their nominal stance on the floor, a 15 cm step rises 8 cm
  // behind the front feet's nominal x: LF and RH (in the air from t = 0, trot) swing from the floor
  // onto the step. The trajectory, evaluated from the frame's coefficients, stays `clearance` above
  // the map's cells during the transfer and never goes into the map.
  const Matrix3X h = nominalStance(Vector3(0, 0, kBaseHeight));
  MapSpec spec;
  spec.step_x = h(0, 0) - 0.08;
  spec.step_height = 0.15;
  const GridGeometry g = mapGeometry();
  const auto ground = [&](const Vector3& p) {
    Index cell = Index::Zero();
    EXPECT_TRUE(g.indexOf(p.head<2>(), cell));
    return g.centerOf(cell).x() >= spec.step_x ? spec.step_height : 0.0;
  };
  for (const double clearance : {0.05, 0.08}) {
    SCOPED_TRACE(clearance);
    const std::string config = ::testing::TempDir() + "/footholds_clearance.yaml";
    std::ofstream(config) << "swing: {clearance: " << clearance << ", normal_offset: " << clearance
                          << ", apex_height: 0.02}\n";
    const std::vector<io::Frame> in = {elevationMap(0.0, 0, spec), state(0.0, 0, 0.0, 0.0, -0.15)};
    const ProcessResult r = footholds({"--config", config}, stream(in));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto sw = ofType(test::decode(r.out), fb::Payload::SwingTrajectories);
    ASSERT_EQ(sw.size(), 1u);
    int over_step = 0;
    for (const fb::SwingTrajectory* t : *sw[0].payload<fb::SwingTrajectories>()->legs()) {
      const auto* segs = t->trajectory()->segments();
      const double t0 = segs->Get(0)->start(), t1 = segs->Get(1)->start(),
                   t3 = segs->Get(3)->start(),
                   t4 = segs->Get(3)->start() + segs->Get(3)->duration();
      EXPECT_LT((swingAt(*t, t0) - vec(t->liftoff())).norm(), 1e-9);
      EXPECT_LT((swingAt(*t, t4) - vec(t->touchdown())).norm(), 1e-9);
      if (t->leg() != 0) continue;  // the front leg goes up the step
      ++over_step;
      const double radius = model().leg(0).foot_radius;
      EXPECT_NEAR(t->touchdown()->z(), 0.15 + radius, 1e-6);  // the centre, on top of the step
      EXPECT_NEAR(t->liftoff()->z(), radius, 1e-12);
      double least = 1e9;
      for (int j = 0; j <= 4000; ++j) {
        const Vector3 p = swingAt(*t, t1 + (t3 - t1) * j / 4000.0);
        least = std::min(least, p.z() - radius - ground(p));  // the sphere's lowest point
      }
      EXPECT_GE(least, clearance - 1e-6);
      for (int j = 0; j <= 4000; ++j) {
        const Vector3 p = swingAt(*t, t0 + (t4 - t0) * j / 4000.0);
        EXPECT_GE(p.z() - radius - ground(p), -1e-6) << j;
      }
    }
    EXPECT_EQ(over_step, 1);
  }
}

TEST(Footholds, CommandedGaitTakesOverAtTheCycleBoundary) {
  // Asked for during tick 1 (t = 0.4) of the trot started at t = 0: pace from t = 0.8.
  std::vector<io::Frame> in;
  const std::vector<double> times = {0.0, 0.4, 0.7975, 0.8, 1.0};
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (k == 1) in.push_back(command(0.2, 0, 0.0, "pace"));
    in.push_back(state(times[k], k));
  }
  in.push_back(command(1.0, 4, 0.0, "gallop"));
  in.push_back(state(1.0025, 5));
  const ProcessResult r = footholds({}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  const auto schedules = ofType(out, fb::Payload::ContactSchedule);
  ASSERT_EQ(schedules.size(), 6u);
  const std::vector<std::string> expected = {"trot", "trot", "trot", "pace", "pace", "pace"};
  for (std::size_t k = 0; k < schedules.size(); ++k) {
    EXPECT_EQ(schedules[k].payload<fb::ContactSchedule>()->gait()->str(), expected[k]) << k;
  }
  const auto events = ofType(out, fb::Payload::Event);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].payload<fb::Event>()->code()->str(), "gait_switch");
  EXPECT_EQ(events[0].seq(), 3u);
  EXPECT_EQ(events[1].payload<fb::Event>()->code()->str(), "unknown_gait");
  EXPECT_EQ(events[1].payload<fb::Event>()->level(), fb::EventLevel::Warning);
}

TEST(Footholds, GaitCommandedBeforeTheFirstTickStartsAtOnce) {
  // No gait runs yet, so none has a cycle to finish: the commanded stand replaces --gait trot.
  const std::vector<io::Frame> in = {command(0.0, 0, 0.0, "stand"), state(0.0, 0), state(kTick, 1)};
  const ProcessResult r = footholds({"--gait", "trot"}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  const auto schedules = ofType(out, fb::Payload::ContactSchedule);
  ASSERT_EQ(schedules.size(), 2u);
  for (const io::Frame& f : schedules) {
    const fb::ContactSchedule& s = *f.payload<fb::ContactSchedule>();
    EXPECT_EQ(s.gait()->str(), "stand");
    for (const fb::LegSchedule* leg : *s.legs()) EXPECT_TRUE(leg->contact());
    ASSERT_EQ(s.support()->size(), 1u);  // four feet over the whole horizon
    EXPECT_EQ(s.support()->Get(0)->vertices()->size(), 4u);
  }
  EXPECT_TRUE(ofType(out, fb::Payload::Event).empty());
  for (const io::Frame& f : ofType(out, fb::Payload::SwingTrajectories)) {
    EXPECT_EQ(f.payload<fb::SwingTrajectories>()->legs()->size(), 0u);
  }
}

TEST(Footholds, ConfigSetsThePlannerAndRejectsUnknownKeys) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/footholds_good.yaml", bad = dir + "/footholds_bad.yaml";
  std::ofstream(good) << "horizon: 0.5\nswing: {apex_height: 0.2}\n"
                         "footholds:\n  default_offset: {LF: {x: 0.05, y: 0.0}}\n";
  std::ofstream(bad) << "footholds: {safety_margn: 0.1}\n";
  const std::vector<io::Frame> in = {state(0.0, 0)};
  const ProcessResult r = footholds({"--config", good}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  const auto s = ofType(out, fb::Payload::ContactSchedule);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].payload<fb::ContactSchedule>()->horizon(), 0.5);
  const auto sw = ofType(out, fb::Payload::SwingTrajectories);
  ASSERT_EQ(sw[0].payload<fb::SwingTrajectories>()->legs()->size(), 2u);
  for (const fb::SwingTrajectory* t : *sw[0].payload<fb::SwingTrajectories>()->legs()) {
    EXPECT_NEAR(t->apex_height(), 0.2, 1e-12);
  }
  const auto fh = ofType(out, fb::Payload::Footholds);
  const Matrix3X h = hips(Vector3(0, 0, kBaseHeight));
  EXPECT_NEAR(fh[0].payload<fb::Footholds>()->legs()->Get(0)->nominal()->x(), h(0, 0) + 0.05, 1e-9);
  // default_stance: hip puts the default footholds right under the hips.
  const std::string under = dir + "/footholds_hip.yaml";
  std::ofstream(under) << "footholds: {default_stance: hip}\n";
  const ProcessResult r_hip = footholds({"--config", under}, stream(in));
  ASSERT_EQ(r_hip.status, 0) << r_hip.err;
  const auto fh_hip = ofType(test::decode(r_hip.out), fb::Payload::Footholds);
  ASSERT_EQ(fh_hip.size(), 1u);
  for (int i = 0; i < 4; ++i) {
    const Vector3 under_hip(h(0, i), h(1, i), 0.0);
    EXPECT_LT(
        (vec(fh_hip[0].payload<fb::Footholds>()->legs()->Get(i)->nominal()) - under_hip).norm(),
        1e-9);
  }
  expectOneLine(footholds({"--config", bad}, stream(in)), 64, "safety_margn: unknown key");
  expectOneLine(footholds({"--gait", "gallop"}, stream(in)), 64, "--gait gallop");
}

TEST(Footholds, StatsSummarizeTheRun) {
  std::vector<io::Frame> in = {elevationMap(0.0, 0)};
  for (int k = 0; k < 3; ++k) in.push_back(state(k * kTick, k));
  const ProcessResult r = footholds({"--stats"}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.errLines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("footholds: 3 ticks (3 terrain-aware, 0 LIP-only), 3 QP solves, 0 not "
                       "optimal, 0 kept the previous solution"),
            std::string::npos)
      << r.err;
  const ProcessResult timed = footholds({"--stats", "--timing", "--no-terrain"}, stream(in));
  ASSERT_EQ(timed.status, 0) << timed.err;
  const auto lines = timed.errLines();
  ASSERT_EQ(lines.size(), 3u) << timed.err;
  EXPECT_NE(lines[1].find("terrain-aware: no ticks"), std::string::npos) << lines[1];
  static const std::regex times(
      "^footholds: tick time LIP-only: 3 ticks, mean [0-9.]+ us, min [0-9.]+ us, median [0-9.]+ "
      "us, max [0-9.]+ us$");
  EXPECT_TRUE(std::regex_match(lines[2], times)) << lines[2];
}

TEST(Footholds, JsonOutputCarriesTheSameFrames) {
  const std::vector<io::Frame> in = {state(0.0, 0)};
  const ProcessResult bin = footholds({}, stream(in)), json = footholds({"--json"}, stream(in));
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_EQ(json.out.front(), '{');
  const auto a = test::decode(bin.out), b = test::decode(json.out);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].type(), b[i].type());
}

TEST(Footholds, MalformedInputExits65WithOneLine) {
  // A layer of another size than nx * ny (JSON: a builder would refuse to make it).
  const std::string nine = "[0,0,0,0,0,0,0,0,0]", six = "[1,1,1,1,1,1]";
  for (const char* layer : {"elevation", "normal_y", "score_binary"}) {
    std::string layers;
    for (const char* name : {"elevation", "normal_x", "normal_y", "normal_z", "score_binary"}) {
      layers += std::string(layers.empty() ? "" : ",") + "{\"name\":\"" + name +
                "\",\"data\":" + (std::string(name) == layer ? six : nine) + "}";
    }
    const std::string map_json =
        "{\"stamp\":0,\"seq\":0,\"payload_type\":\"ElevationMap\",\"payload\":{"
        "\"resolution\":0.02,\"nx\":3,\"ny\":3,\"origin\":{\"x\":0,\"y\":0},\"layers\":[" +
        layers + "]}}\n";
    test::expectMalformed(
        "footholds", footholds({}, map_json + test::encode({state(0.0, 0)}, io::Encoding::Json)),
        "has 6 values, nx * ny = 9");
  }
  test::expectMalformed("footholds", footholds({}, stream({state(0.0, 0, 0.0, 0.0, 0.0, 3)})),
                        "RobotState has 3 feet, the robot 4 legs");
  // A NaN where the format wants a finite number (the stream layer's check).
  const std::string nan_state =
      "{\"stamp\":0,\"seq\":0,\"payload_type\":\"RobotState\",\"payload\":{\"base_pose\":"
      "{\"position\":{\"x\":NaN,\"y\":0,\"z\":0.5},\"orientation\":{\"w\":1,\"x\":0,\"y\":0,"
      "\"z\":0}}}}\n";
  test::expectMalformed("footholds", footholds({}, nan_state), "NaN");
  // No robot at all.
  const ProcessResult no_robot = test::runProcess({FOOTHOLDS_BINARY, "--gait-dir", kGaitDir},
                                                  stream({state(0.0, 0)}), std::size_t{1} << 30);
  expectOneLine(no_robot, 65, "no RobotModel frame before the RobotState at seq 0");
}

// A RobotModel frame's parameters are read (a record's, or hand-edited ones): a name that is
// no parameter, a vector of the wrong size and inconsistent limits are malformed data, named.
TEST(Footholds, RobotModelParametersAreReadAndChecked) {
  const robot::RobotDescription d = robot::readRobotDescription(kUrdf, kRobotConfig);
  const auto robot_frame = [&](const std::string& name, std::vector<double> values) {
    io::FrameBuilder b;
    auto& f = b.fbb();
    std::vector<flatbuffers::Offset<fb::RobotParameter>> parameters = {fb::CreateRobotParameter(
        f, f.CreateString(name), f.CreateString("m"), f.CreateVector(values),
        fb::ParameterSource::Stream, f.CreateString("edited"))};
    const auto p = f.CreateVector(parameters);
    return b.finish(
        fb::CreateRobotModel(f, f.CreateString("anymal_class"), f.CreateString(d.urdf_text),
                             f.CreateString(d.config_text), 0, 0, 0, p),
        {0.0, 0, "frames"});
  };
  const auto run = [&](const io::Frame& robot) {
    return test::runProcess({FOOTHOLDS_BINARY, "--gait-dir", kGaitDir},
                            stream({robot, state(0.0, 0)}), std::size_t{1} << 30);
  };
  expectOneLine(run(robot_frame("massive", {1.0})), 65,
                "RobotModel parameter massive: not a robot parameter");
  expectOneLine(run(robot_frame("LF.nominal_joints", {0.0, 0.7})), 65,
                "RobotModel parameter LF.nominal_joints: expected 3 values, got 2");
  expectOneLine(run(robot_frame("d_min", {0.9})), 65, "d_min: must be below d_max");
  // A valid edit is accepted.
  const ProcessResult ok = run(robot_frame("d_max", {0.6}));
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(Footholds, MapWithoutScoreIsUsedForHeightsWithOneWarning) {
  MapSpec spec;
  spec.score = false;
  std::vector<io::Frame> in = {elevationMap(0.0, 0, spec)};
  for (int k = 0; k < 3; ++k) in.push_back(state(k * kTick, k));
  const ProcessResult r = footholds({}, stream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find("without a score_binary layer"), std::string::npos) << lines[0];
  EXPECT_EQ(ofType(test::decode(r.out), fb::Payload::Footholds).size(), 3u);
}

}  // namespace
}  // namespace stride
