#include "stride/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <span>

#include "stride/common/yaml_section.hpp"
#include "stride/sim/heightmap_image.hpp"

namespace stride::sim {
namespace {

// A YAML node with its key path, and strict typed accessors that name the path on error.
class Node {
 public:
  Node(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  bool isMap() const { return node_.IsMap(); }
  bool isNull() const { return !node_ || node_.IsNull(); }
  const YAML::Node& raw() const { return node_; }

  // The name of one of this mapping's keys; a complex key is a ScenarioError (plainKeyName).
  std::string keyName(const YAML::Node& key) const {
    if (std::optional<std::string> name = plainKeyName(key)) return *name;
    fail(kComplexKeyMessage);
  }

  void requireMap() const {
    if (!node_.IsMap()) fail("expected a mapping of keys");
  }
  // Rejects keys outside `allowed`.
  void allowOnly(std::initializer_list<const char*> allowed) const {
    requireMap();
    for (const auto& kv : node_) {
      const std::string key = keyName(kv.first);
      if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }) ==
          allowed.end()) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        throw ScenarioError(join(key), "unknown key (expected one of: " + list + ")");
      }
    }
  }
  bool has(const char* key) const { return node_.IsMap() && node_[key] && !node_[key].IsNull(); }
  Node operator[](const char* key) const { return Node(node_[key], join(key)); }
  Node at(std::size_t i) const { return Node(node_[i], path_ + "[" + std::to_string(i) + "]"); }
  std::size_t size() const { return node_.size(); }

  double number() const {
    if (!node_.IsScalar()) fail("expected a number");
    try {
      const double v = node_.as<double>();
      if (std::isnan(v)) fail("expected a number, got NaN");
      return v;
    } catch (const YAML::Exception&) {
      fail("expected a number, got \"" + node_.Scalar() + "\"");
    }
    return 0.0;
  }
  double finite() const {
    const double v = number();
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
  double positive() const {
    const double v = finite();
    if (!(v > 0.0)) fail("must be > 0, got " + node_.Scalar());
    return v;
  }
  double nonNegative() const {
    const double v = finite();
    if (!(v >= 0.0)) fail("must be >= 0, got " + node_.Scalar());
    return v;
  }
  std::int64_t integer() const {
    if (!node_.IsScalar()) fail("expected an integer");
    try {
      return node_.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      fail("expected an integer, got \"" + node_.Scalar() + "\"");
    }
    return 0;
  }
  std::uint64_t unsignedInteger() const {
    const std::int64_t v = integer();
    if (v < 0) fail("must be >= 0");
    return static_cast<std::uint64_t>(v);
  }
  bool boolean() const {
    if (!node_.IsScalar()) fail("expected true or false");
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      fail("expected true or false, got \"" + node_.Scalar() + "\"");
    }
    return false;
  }
  std::string string() const {
    if (!node_.IsScalar()) fail("expected a string");
    return node_.Scalar();
  }
  // A sequence of exactly n finite numbers.
  std::vector<double> numbers(std::size_t n) const {
    if (!node_.IsSequence() || node_.size() != n)
      fail("expected a list of " + std::to_string(n) + " numbers");
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = at(i).number();
    return v;
  }
  void requireSequence() const {
    if (!node_.IsSequence()) fail("expected a list");
  }

  [[noreturn]] void fail(const std::string& message) const { throw ScenarioError(path_, message); }

 private:
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node node_;
  std::string path_;
};

double numberOr(const Node& parent, const char* key, double fallback) {
  return parent.has(key) ? parent[key].finite() : fallback;
}
double positiveOr(const Node& parent, const char* key, double fallback) {
  return parent.has(key) ? parent[key].positive() : fallback;
}
double nonNegativeOr(const Node& parent, const char* key, double fallback) {
  return parent.has(key) ? parent[key].nonNegative() : fallback;
}

// [lo, hi] with lo < hi; either may be -.inf / .inf.
void interval(const Node& n, double& lo, double& hi) {
  const std::vector<double> v = n.numbers(2);
  if (!(v[0] < v[1])) n.fail("expected [min, max] with min < max");
  lo = v[0];
  hi = v[1];
}

Region parseRegion(const Node& n) {
  n.allowOnly({"x", "y"});
  Region r;
  if (n.has("x")) interval(n["x"], r.x_min, r.x_max);
  if (n.has("y")) interval(n["y"], r.y_min, r.y_max);
  return r;
}

Axis parseAxis(const Node& n) {
  Axis a;
  a.origin = Position(numberOr(n, "x", 0.0), numberOr(n, "y", 0.0));
  a.yaw = numberOr(n, "yaw", 0.0);
  return a;
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

std::string readFile(const Node& key, const std::string& path, const FileReader& read) {
  try {
    return read(path);
  } catch (const std::exception& e) {
    throw ScenarioError(key.path(), "cannot read " + path + ": " + e.what(),
                        ScenarioError::kNoInput);
  }
}

struct Context {
  std::string base_dir;
  const FileReader& read;
};

TerrainShape parseShape(const std::string& kind, const Node& n, const Context& ctx,
                        const Region& region) {
  n.requireMap();
  if (kind == "flat") {
    n.allowOnly({"height"});
    return Flat{numberOr(n, "height", 0.0)};
  }
  if (kind == "step") {
    n.allowOnly({"x", "y", "yaw", "height", "length"});
    if (!n.has("height")) n.fail("needs height");
    return Step{parseAxis(n), n["height"].finite(), positiveOr(n, "length", kUnbounded)};
  }
  if (kind == "slanted_step") {
    n.allowOnly({"x", "angle", "height", "length"});
    if (!n.has("height")) n.fail("needs height");
    const double angle = numberOr(n, "angle", 0.0);
    if (std::abs(angle) >= 0.5 * std::numbers::pi) n["angle"].fail("must be within (-pi/2, pi/2)");
    return SlantedStep{numberOr(n, "x", 0.0), angle, n["height"].finite(),
                       positiveOr(n, "length", kUnbounded)};
  }
  if (kind == "stairs") {
    n.allowOnly({"x", "y", "yaw", "rise", "run", "count"});
    if (!n.has("rise")) n.fail("needs rise");
    Stairs s{parseAxis(n), n["rise"].finite(), positiveOr(n, "run", 0.3), 1};
    if (n.has("count")) {
      const std::int64_t c = n["count"].integer();
      if (c < 1 || c > 10000) n["count"].fail("must be in [1, 10000]");
      s.count = static_cast<int>(c);
    }
    return s;
  }
  if (kind == "slope") {
    n.allowOnly({"x", "y", "yaw", "angle", "from", "to"});
    if (!n.has("angle")) n.fail("needs angle");
    Slope s{parseAxis(n), n["angle"].finite()};
    if (std::abs(s.angle) >= 0.5 * std::numbers::pi)
      n["angle"].fail("must be within (-pi/2, pi/2)");
    if (n.has("from")) s.from = n["from"].number();
    if (n.has("to")) s.to = n["to"].number();
    if (!(s.from < s.to)) n.fail("needs from < to");
    return s;
  }
  if (kind == "gap") {
    n.allowOnly({"x", "y", "yaw", "width", "depth"});
    if (!n.has("width")) n.fail("needs width");
    return Gap{parseAxis(n), n["width"].positive(), nonNegativeOr(n, "depth", 1.0)};
  }
  if (kind == "stepping_stones") {
    n.allowOnly({"stone", "spacing", "depth"});
    SteppingStones s{positiveOr(n, "stone", 0.25), positiveOr(n, "spacing", 0.35),
                     nonNegativeOr(n, "depth", 0.5)};
    if (s.stone > s.spacing) n.fail("needs stone <= spacing");
    if (!std::isfinite(region.x_min) || !std::isfinite(region.y_min))
      n.fail("needs a region with finite x and y bounds (the field of stones)");
    return s;
  }
  if (kind == "rough") {
    n.allowOnly({"amplitude", "wavelength", "seed"});
    Rough r{nonNegativeOr(n, "amplitude", 0.02), positiveOr(n, "wavelength", 0.3), 0};
    if (n.has("seed")) r.seed = n["seed"].unsignedInteger();
    return r;
  }
  if (kind == "heightmap") {
    n.allowOnly({"file", "resolution", "min_height", "max_height", "center"});
    if (!n.has("file")) n.fail("needs file");
    Heightmap m;
    const std::string path = resolve(ctx.base_dir, n["file"].string());
    const std::string bytes = readFile(n["file"], path, ctx.read);
    try {
      m.image = decodeHeightmapImage(
          std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                        bytes.size()),
          path);
    } catch (const std::exception& e) {
      throw ScenarioError(n["file"].path(), e.what());
    }
    m.resolution = positiveOr(n, "resolution", 0.02);
    m.min_height = numberOr(n, "min_height", 0.0);
    m.max_height = numberOr(n, "max_height", 1.0);
    if (n.has("center")) {
      const std::vector<double> c = n["center"].numbers(2);
      m.center = Position(c[0], c[1]);
    }
    return m;
  }
  throw ScenarioError(n.path(),
                      "unknown terrain feature (expected one of: flat, step, "
                      "slanted_step, stairs, slope, gap, stepping_stones, rough, "
                      "heightmap)");
}

void parseTerrain(const Node& n, const Context& ctx, ScenarioTerrain& out) {
  n.allowOnly({"center", "size", "resolution", "friction", "features", "friction_regions"});
  if (n.has("center")) {
    const std::vector<double> c = n["center"].numbers(2);
    out.center = Position(c[0], c[1]);
  }
  if (n.has("size")) {
    const std::vector<double> s = n["size"].numbers(2);
    if (!(s[0] > 0.0 && s[1] > 0.0)) n["size"].fail("must be > 0 along x and y");
    out.size = Position(s[0], s[1]);
  }
  out.resolution = positiveOr(n, "resolution", out.resolution);
  if (out.size.x() / out.resolution * out.size.y() / out.resolution > 64e6)
    n["resolution"].fail("gives more than 64 million heightfield nodes");
  if (n.has("friction")) out.terrain.setFriction(n["friction"].nonNegative());
  if (n.has("features")) {
    const Node list = n["features"];
    list.requireSequence();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Node item = list.at(i);
      item.requireMap();
      std::string kind;
      for (const auto& kv : item.raw()) {
        const std::string key = item.keyName(kv.first);
        if (key == "region") continue;
        if (!kind.empty())
          item.fail("one feature per list item (found " + kind + " and " + key + ")");
        kind = key;
      }
      if (kind.empty()) item.fail("needs a feature (flat, step, stairs, ...)");
      const Region region = item.has("region") ? parseRegion(item["region"]) : Region{};
      out.terrain.add(parseShape(kind, item[kind.c_str()], ctx, region), region);
    }
  }
  if (n.has("friction_regions")) {
    const Node list = n["friction_regions"];
    list.requireSequence();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Node item = list.at(i);
      item.allowOnly({"region", "friction"});
      if (!item.has("region") || !item.has("friction")) item.fail("needs region and friction");
      out.terrain.addFriction(parseRegion(item["region"]), item["friction"].nonNegative());
    }
  }
}

Quaternion parseQuaternion(const Node& n) {
  const std::vector<double> q = n.numbers(4);
  const Quaternion out(q[0], q[1], q[2], q[3]);
  if (!(out.norm() > 1e-6)) n.fail("must be a nonzero quaternion [w, x, y, z]");
  return out.normalized();
}

void parseRobot(const Node& n, const Context& ctx, bool load, ScenarioRobot& out) {
  n.allowOnly({"urdf", "config", "position", "orientation", "yaw", "joints"});
  if (n.has("urdf")) {
    out.urdf_path = resolve(ctx.base_dir, n["urdf"].string());
    if (load) out.urdf_text = readFile(n["urdf"], out.urdf_path, ctx.read);
  }
  if (n.has("config")) {
    out.config_path = resolve(ctx.base_dir, n["config"].string());
    if (load) out.config_text = readFile(n["config"], out.config_path, ctx.read);
  }
  if (n.has("position")) {
    const Node pos = n["position"];
    const bool with_z = pos.raw().IsSequence() && pos.size() == 3;
    const std::vector<double> p = pos.raw().IsSequence() && pos.size() == 2
                                      ? pos.numbers(2)
                                      : pos.numbers(3);  // fails naming the key otherwise
    for (double v : p)
      if (!std::isfinite(v)) pos.fail("must be finite");
    out.position = Position3(p[0], p[1], with_z ? p[2] : 0.0);
    out.auto_height = !with_z;
  }
  if (n.has("orientation") && n.has("yaw")) n.fail("give orientation or yaw, not both");
  if (n.has("orientation")) out.orientation = parseQuaternion(n["orientation"]);
  if (n.has("yaw"))
    out.orientation = Quaternion(Eigen::AngleAxisd(n["yaw"].finite(), Vector3::UnitZ()));
  if (n.has("joints")) {
    const Node j = n["joints"];
    j.requireMap();
    for (const auto& kv : j.raw()) {
      const std::string name = j.keyName(kv.first);
      out.joints[name] = j[name.c_str()].finite();
    }
  }
}

void parseSensor(const Node& n, ScenarioSensor& out) {
  n.allowOnly({"enabled", "link", "offset", "width", "height", "fov", "vertical_fov", "rate",
               "range", "noise"});
  DepthSensorConfig& c = out.config;
  if (n.has("enabled")) out.enabled = n["enabled"].boolean();
  if (n.has("link")) c.link = n["link"].string();
  if (n.has("offset")) {
    const Node o = n["offset"];
    out.has_offset = true;
    o.allowOnly({"position", "orientation"});
    if (o.has("position")) {
      const std::vector<double> p = o["position"].numbers(3);
      c.link_T_sensor.translation() = Vector3(p[0], p[1], p[2]);
    }
    if (o.has("orientation"))
      c.link_T_sensor.linear() = parseQuaternion(o["orientation"]).toRotationMatrix();
  }
  auto pixels = [&](const char* key, int& v) {
    if (!n.has(key)) return;
    const std::int64_t p = n[key].integer();
    if (p < 1 || p > 4096) n[key].fail("must be in [1, 4096]");
    v = static_cast<int>(p);
  };
  pixels("width", c.width);
  pixels("height", c.height);
  if (n.has("fov")) {
    c.horizontal_fov = n["fov"].positive();
    if (c.horizontal_fov >= std::numbers::pi) n["fov"].fail("must be < pi");
  }
  if (n.has("vertical_fov")) {
    c.vertical_fov = n["vertical_fov"].positive();
    if (c.vertical_fov >= std::numbers::pi) n["vertical_fov"].fail("must be < pi");
  }
  c.rate = positiveOr(n, "rate", c.rate);
  if (n.has("range")) {
    interval(n["range"], c.min_range, c.max_range);
    if (c.min_range < 0.0 || !std::isfinite(c.max_range))
      n["range"].fail("expected [min, max] with 0 <= min < max, max finite");
  }
  if (n.has("noise")) {
    const Node z = n["noise"];
    if (z.raw().IsScalar()) {
      c.add_noise = z.boolean();
    } else {
      z.allowOnly({"a", "b", "c", "k"});
      c.noise.a = nonNegativeOr(z, "a", c.noise.a);
      c.noise.b = nonNegativeOr(z, "b", c.noise.b);
      c.noise.c = numberOr(z, "c", c.noise.c);
      c.noise.k = nonNegativeOr(z, "k", c.noise.k);
    }
  }
}

}  // namespace

int Scenario::physicsStepsPerTick() const {
  return static_cast<int>(std::lround(physics_rate / control_rate));
}

Scenario parseScenario(const std::string& yaml_text, const std::string& name,
                       const std::string& base_dir, const FileReader& read, bool load_robot) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("",
                        "not valid YAML: line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  Scenario s;
  s.name = name;
  if (!doc || doc.IsNull()) return s;  // an empty scenario: every default
  const Node root(doc, "");
  root.allowOnly({"robot", "terrain", "sensor", "rates", "commands", "pushes", "duration", "seed",
                  "goal", "fall", "physics", "hold"});
  const Context ctx{base_dir, read};
  if (root.has("robot")) parseRobot(root["robot"], ctx, load_robot, s.robot);
  if (root.has("terrain")) parseTerrain(root["terrain"], ctx, s.terrain);
  if (root.has("sensor")) parseSensor(root["sensor"], s.sensor);
  if (root.has("rates")) {
    const Node r = root["rates"];
    r.allowOnly({"physics", "control"});
    s.physics_rate = positiveOr(r, "physics", s.physics_rate);
    s.control_rate = positiveOr(r, "control", s.control_rate);
    const double ratio = s.physics_rate / s.control_rate;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || std::round(ratio) < 1)
      r["physics"].fail("must be a whole multiple of rates.control (" +
                        std::to_string(s.control_rate) + " Hz)");
    if (s.physics_rate > 100000.0) r["physics"].fail("must be <= 100000 Hz");
  }
  if (root.has("duration")) {
    s.duration = root["duration"].positive();
    if (s.duration > kMaxDuration)
      root["duration"].fail("must be <= " + std::to_string(static_cast<int>(kMaxDuration)) +
                            " s, got " + root["duration"].raw().Scalar());
  }
  if (root.has("seed")) s.seed = root["seed"].unsignedInteger();
  if (root.has("commands")) {
    const Node list = root["commands"];
    list.requireSequence();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Node c = list.at(i);
      c.allowOnly({"t", "v_x", "v_y", "omega_z", "gait"});
      VelocityCommandEntry e;
      e.time = nonNegativeOr(c, "t", 0.0);
      e.v_x = numberOr(c, "v_x", 0.0);
      e.v_y = numberOr(c, "v_y", 0.0);
      e.omega_z = numberOr(c, "omega_z", 0.0);
      if (c.has("gait")) e.gait = c["gait"].string();
      if (!s.commands.empty() && e.time < s.commands.back().time)
        c["t"].fail("commands must be in time order");
      s.commands.push_back(e);
    }
  }
  if (root.has("pushes")) {
    const Node list = root["pushes"];
    list.requireSequence();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Node p = list.at(i);
      p.allowOnly({"t", "impulse", "direction", "link"});
      if (!p.has("t") || !p.has("impulse") || !p.has("direction"))
        p.fail("needs t, impulse and direction");
      Push push;
      push.time = p["t"].nonNegative();
      const std::vector<double> d = p["direction"].numbers(3);
      const Vector3 dir(d[0], d[1], d[2]);
      if (!(dir.norm() > 1e-9)) p["direction"].fail("must be a nonzero vector");
      push.impulse = p["impulse"].nonNegative() * dir.normalized();
      if (p.has("link")) push.link = p["link"].string();
      s.pushes.push_back(push);
    }
    std::stable_sort(s.pushes.begin(), s.pushes.end(),
                     [](const Push& a, const Push& b) { return a.time < b.time; });
  }
  if (root.has("goal")) {
    s.goal.enabled = true;
    s.goal.region = parseRegion(root["goal"]);
  }
  if (root.has("fall")) {
    const Node f = root["fall"];
    f.allowOnly({"min_height", "max_tilt"});
    constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();
    if (const double h = numberOr(f, "min_height", kNotGiven); !std::isnan(h))
      s.fall.min_height = h;
    if (f.has("max_tilt")) s.fall.max_tilt = positiveOr(f, "max_tilt", 1.0);
  }
  if (root.has("physics")) {
    const Node p = root["physics"];
    p.allowOnly({"solver_iterations", "erp", "contact_erp", "friction_erp", "cfm", "joint_damping",
                 "joint_friction"});
    if (p.has("solver_iterations")) {
      const std::int64_t it = p["solver_iterations"].integer();
      if (it < 1 || it > 10000) p["solver_iterations"].fail("must be in [1, 10000]");
      s.physics.solver_iterations = static_cast<int>(it);
    }
    auto unit = [&](const char* key, double& v) {
      if (!p.has(key)) return;
      v = p[key].nonNegative();
      if (v > 1.0) p[key].fail("must be in [0, 1]");
    };
    unit("erp", s.physics.erp);
    unit("contact_erp", s.physics.contact_erp);
    unit("friction_erp", s.physics.friction_erp);
    s.physics.cfm = nonNegativeOr(p, "cfm", s.physics.cfm);
    if (p.has("joint_damping")) s.physics.joint_damping = p["joint_damping"].nonNegative();
    if (p.has("joint_friction")) s.physics.joint_friction = p["joint_friction"].nonNegative();
  }
  if (root.has("hold")) {
    const Node h = root["hold"];
    h.allowOnly({"kp", "kd"});
    if (h.has("kp")) s.hold.kp = nonNegativeOr(h, "kp", kDefaultHoldKp);
    if (h.has("kd")) s.hold.kd = nonNegativeOr(h, "kd", kDefaultHoldKd);
  }
  return s;
}

}  // namespace stride::sim
