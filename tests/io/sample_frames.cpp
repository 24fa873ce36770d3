#include "sample_frames.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stride/io/schema.hpp"

namespace stride::test {

namespace {

using fb::Vec3;

constexpr double kTiny = 1e-7;                          // GenerateText prints 0.0
constexpr double kSubnormal = 4.9406564584124654e-324;  // smallest double
constexpr float kFloatThird = 1.0f / 3.0f;              // 0.33333334 as float32
constexpr float kFloatSubnormal = 1.4e-45f;             // smallest float

fb::FrameT header(std::uint64_t seq, double stamp, const char* source) {
  fb::FrameT f;
  f.version = io::kFormatVersion;
  f.stamp = stamp;
  f.seq = seq;
  f.source = source;
  f.compute_time = 3.0517578125e-05;
  return f;
}

std::unique_ptr<fb::PiecewisePolynomialT> quinticSpline(std::uint8_t dims, int segments) {
  auto p = std::make_unique<fb::PiecewisePolynomialT>();
  p->dimensions = dims;
  p->degree = 5;
  for (int s = 0; s < segments; ++s) {
    auto seg = std::make_unique<fb::PolynomialSegmentT>();
    seg->start = 0.1 * s;
    seg->duration = 0.1;
    for (int i = 0; i < dims * 6; ++i) seg->coefficients.push_back(std::ldexp(1.0, -i) + kTiny);
    p->segments.push_back(std::move(seg));
  }
  return p;
}

std::unique_ptr<fb::SolveInfoT> solveInfo(fb::SolveStatus status) {
  auto s = std::make_unique<fb::SolveInfoT>();
  s->status = status;
  s->iterations = 17;
  s->cost = 0.1;
  s->max_violation = kSubnormal;
  s->variables = 24;
  s->equalities = 6;
  s->inequalities = 40;
  s->solver = "goldfarb-idnani";
  return s;
}

std::unique_ptr<fb::SupportPolygonT> supportPolygon(double t0) {
  auto s = std::make_unique<fb::SupportPolygonT>();
  s->interval = std::make_unique<fb::Interval>(t0, t0 + 0.25);
  s->legs = {0, 3};
  s->vertices = {Vec3(0.3, 0.2, 0.0), Vec3(-0.3, -0.2, 0.14)};
  return s;
}

}  // namespace

fb::FrameT robotStateObject(std::uint64_t seq) {
  fb::FrameT f = header(seq, 0.0025 * static_cast<double>(seq), "simulate");
  f.compute_time = 0.0;
  fb::RobotStateT s;
  s.base_pose =
      std::make_unique<fb::Pose>(Vec3(0.1, -0.2, 0.45), fb::Quat(0.9998, 0.01, -0.02, 0.0001));
  s.base_twist = std::make_unique<fb::Twist>(Vec3(0.5, 0.0, -kTiny), Vec3(0.0, 0.01, 0.3));
  for (int j = 0; j < 12; ++j) {
    s.joint_position.push_back(0.1 * j - 0.6);
    s.joint_velocity.push_back(kTiny * j);
    s.joint_torque.push_back(-1.5 * j);
  }
  for (int leg = 0; leg < 4; ++leg) {
    auto foot = std::make_unique<fb::FootStateT>();
    foot->contact = leg % 2 == 0;
    foot->position = std::make_unique<Vec3>(leg < 2 ? 0.3 : -0.3, leg % 2 ? -0.2 : 0.2, 0.02);
    foot->force = std::make_unique<Vec3>(0.0, 0.0, foot->contact ? 98.1 : 0.0);
    foot->normal = std::make_unique<Vec3>(0.0, 0.0, foot->contact ? 1.0 : 0.0);
    s.feet.push_back(std::move(foot));
  }
  f.payload.Set(std::move(s));
  return f;
}

fb::FrameT elevationMapObject(std::uint32_t nx, std::uint32_t ny, int layers) {
  fb::FrameT f = header(40, 0.1, "map-fuse");
  fb::ElevationMapT m;
  m.resolution = 0.02;
  m.nx = nx;
  m.ny = ny;
  m.origin = std::make_unique<fb::Vec2>(-1.0 + kTiny, -0.5);
  static const char* names[] = {"elevation",   "variance", "upper_bound", "lower_bound",
                                "last_update", "normal_x", "normal_y",    "normal_z"};
  for (int l = 0; l < layers; ++l) {
    auto layer = std::make_unique<fb::MapLayerT>();
    layer->name = l < 8 ? names[l] : "layer" + std::to_string(l);
    layer->data.resize(std::size_t{nx} * ny);
    for (std::size_t i = 0; i < layer->data.size(); ++i) {
      layer->data[i] = static_cast<float>(i % 97) * kFloatThird + static_cast<float>(l);
    }
    if (!layer->data.empty()) layer->data[layer->data.size() / 2] = kFloatSubnormal;
    m.layers.push_back(std::move(layer));
  }
  // Keys sorted by name, as the FlatBuffers parser sorts them.
  std::sort(m.layers.begin(), m.layers.end(),
            [](const auto& a, const auto& b) { return a->name < b->name; });
  f.payload.Set(std::move(m));
  return f;
}

std::vector<fb::FrameT> sampleFrameObjects() {
  std::vector<fb::FrameT> frames;

  {  // RobotModel: strings that need escaping in JSON.
    fb::FrameT f = header(0, 0.0, "frames");
    fb::RobotModelT m;
    m.name = "quad \"α\"";
    m.urdf = "<robot name=\"quad\">\n\t<link name=\"base\"/>\\\x01\n</robot>";
    m.config = "legs: [LF, RF, LH, RH]\n";
    m.legs = {"LF", "RF", "LH", "RH"};
    m.feet = {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"};
    for (const char* leg : {"LF", "RF", "LH", "RH"}) {
      for (const char* j : {"_HAA", "_HFE", "_KFE"}) m.joints.push_back(std::string(leg) + j);
    }
    f.payload.Set(std::move(m));
    frames.push_back(std::move(f));
  }
  frames.push_back(robotStateObject(std::numeric_limits<std::uint64_t>::max()));
  {
    fb::FrameT f = header(8, 0.02, "simulate");
    fb::PointCloudT c;
    c.sensor = "depth_camera";
    c.sensor_pose = std::make_unique<fb::Pose>(Vec3(0.4, 0.0, 0.5), fb::Quat(0.5, -0.5, 0.5, -0.5));
    c.pose_covariance.assign(36, 0.0);
    for (int i = 0; i < 6; ++i) c.pose_covariance[static_cast<std::size_t>(i * 7)] = 1e-6 * (i + 1);
    for (int i = 0; i < 30; ++i) c.points.push_back(kFloatThird * static_cast<float>(i) - 2.0f);
    c.points[4] = kFloatSubnormal;
    c.noise = std::make_unique<fb::SensorNoiseT>();
    c.noise->a = 0.001;
    f.payload.Set(std::move(c));
    frames.push_back(std::move(f));
  }
  frames.push_back(elevationMapObject(5, 3, 3));
  {
    fb::FrameT f = header(1, 0.0025, "frames");
    fb::VelocityCommandT v;
    v.v_x = 0.5;
    v.v_y = -0.1;
    v.omega_z = kTiny;
    v.gait = "trot";
    f.payload.Set(std::move(v));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(9, 0.0225, "footholds");
    fb::ContactScheduleT s;
    s.gait = "trot";
    s.cycle_time = 0.8;
    s.phase = 0.1;
    s.horizon = 1.6;
    for (int leg = 0; leg < 4; ++leg) {
      auto l = std::make_unique<fb::LegScheduleT>();
      l->contact = leg % 3 == 0;
      l->phase = 0.25 * leg;
      l->contacts = {fb::Interval(0.0, 0.4), fb::Interval(0.8, 1.2)};
      s.legs.push_back(std::move(l));
    }
    s.support.push_back(supportPolygon(0.0));
    s.support.push_back(supportPolygon(0.25));
    f.payload.Set(std::move(s));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(9, 0.0225, "footholds");
    fb::FootholdsT h;
    h.plane = std::make_unique<fb::Pose>(Vec3(0.0, 0.0, 0.1), fb::Quat(1.0, 0.0, 0.0, 0.0));
    for (int leg = 0; leg < 4; ++leg) {
      auto l = std::make_unique<fb::LegFootholdT>();
      l->touchdown_time = 0.4;
      l->nominal = std::make_unique<Vec3>(0.3, 0.2, 0.0);
      l->lip = std::make_unique<Vec3>(0.32, 0.2, 0.0);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      l->edge = leg == 0 ? std::make_unique<Vec3>(0.31, 0.2, 0.14)
                         : std::make_unique<Vec3>(nan, nan, nan);
      l->corrected = std::make_unique<Vec3>(0.36, 0.2, 0.14);
      l->optimized = std::make_unique<Vec3>(0.35, 0.21, 0.14);
      l->step_over = leg == 0;
      h.legs.push_back(std::move(l));
    }
    h.solve = solveInfo(fb::SolveStatus::Optimal);
    h.terrain = true;
    f.payload.Set(std::move(h));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(9, 0.0225, "footholds");
    fb::SwingTrajectoriesT s;
    for (std::uint8_t leg : {1, 2}) {
      auto t = std::make_unique<fb::SwingTrajectoryT>();
      t->leg = leg;
      t->liftoff = std::make_unique<Vec3>(0.3, -0.2, 0.0);
      t->touchdown = std::make_unique<Vec3>(0.45, -0.2, 0.14);
      t->touchdown_normal = std::make_unique<Vec3>(0.0, 0.0, 1.0);
      t->apex_height = 0.08;
      t->trajectory = quinticSpline(3, 2);
      s.legs.push_back(std::move(t));
    }
    f.payload.Set(std::move(s));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(10, 0.025, "com-plan");
    fb::MotionPlanT p;
    p.mode = "optimization";
    p.trajectory = quinticSpline(6, 3);
    p.support.push_back(supportPolygon(0.0));
    p.solve = solveInfo(fb::SolveStatus::MaxIterations);
    f.payload.Set(std::move(p));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(10, 0.025, "wbc-step");
    fb::JointCommandT c;
    for (int j = 0; j < 12; ++j) {
      c.torque.push_back(-20.0 + 3.3 * j);
      c.position.push_back(0.1 * j);
      c.velocity.push_back(-kTiny);
      c.kp.push_back(80.0);
      c.kd.push_back(kSubnormal);
    }
    f.payload.Set(std::move(c));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(11, 0.0275, "com-plan");
    fb::EventT e;
    e.level = fb::EventLevel::Error;
    e.code = "solver_failed";
    e.text = "SQP: infeasible after 30 iterations; keeping the previous plan";
    f.payload.Set(std::move(e));
    frames.push_back(std::move(f));
  }
  {
    fb::FrameT f = header(0, 0.0, "simulate");
    fb::TerrainT t;
    t.resolution = 0.01;
    t.nx = 4;
    t.ny = 3;
    t.origin = std::make_unique<fb::Vec2>(-2.005, -1.5);
    for (int i = 0; i < 12; ++i) t.heights.push_back(i < 6 ? 0.14f : -kTiny * i);
    t.friction = 0.8;
    auto region = std::make_unique<fb::FrictionRegionT>();
    region->min = std::make_unique<fb::Vec2>(-2.0, -1.5);
    region->max = std::make_unique<fb::Vec2>(-1.98, kSubnormal);
    region->friction = 0.25;
    t.friction_regions.push_back(std::move(region));
    f.payload.Set(std::move(t));
    frames.push_back(std::move(f));
  }
  return frames;
}

io::Frame pack(const fb::FrameT& frame) {
  flatbuffers::FlatBufferBuilder fbb;
  fbb.FinishSizePrefixed(fb::Frame::Pack(fbb, &frame), fb::FrameIdentifier());
  return io::Frame::fromBytes({fbb.GetBufferPointer(), fbb.GetSize()});
}

std::vector<io::Frame> sampleFrames() {
  std::vector<io::Frame> frames;
  for (const fb::FrameT& f : sampleFrameObjects()) frames.push_back(pack(f));
  return frames;
}

}  // namespace stride::test
