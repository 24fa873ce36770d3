#include "foxglove.hpp"

#include <cmath>
#include <cstring>
#include <string_view>

#include "stride/io/eigen_view.hpp"
#include "stride/io/json_writer.hpp"
#include "stride/io/number_format.hpp"
#include "stride/io/schema.hpp"
#include "stride/viz/foxglove_schemas.hpp"

namespace stride::viz {

std::uint64_t logTime(double stamp) {
  return stamp > 0.0 ? static_cast<std::uint64_t>(std::llround(stamp * 1e9)) : 0;
}

namespace {

constexpr const char* kTransforms = "foxglove.FrameTransforms";
constexpr const char* kScene = "foxglove.SceneUpdate";
constexpr const char* kGrid = "foxglove.Grid";
constexpr const char* kWorld = "world";

struct Color {
  double r, g, b, a;
};
constexpr Color kFoothold{0.1, 0.8, 0.2, 1.0};
constexpr Color kNominal{0.6, 0.6, 0.6, 0.6};
constexpr Color kSwing{1.0, 0.6, 0.0, 1.0};
constexpr Color kComPlan{0.2, 0.4, 1.0, 1.0};
constexpr Color kZmp{0.9, 0.1, 0.1, 1.0};
constexpr Color kSupport{0.9, 0.8, 0.1, 1.0};
constexpr Color kRobot{0.55, 0.6, 0.7, 0.9};

// JSON text without NaN: Foxglove's JSON parser is strict, so a non-finite number (never
// written by the tools into these fields, but allowed in a few schema fields) becomes 0.
void number(std::string& o, double v) {
  io::appendNumber(o, std::isfinite(v) ? v : 0.0);
}
void time(std::string& o, std::uint64_t ns) {
  o += "{\"sec\":" + std::to_string(ns / 1000000000u) +
       ",\"nsec\":" + std::to_string(ns % 1000000000u) + "}";
}
void vec3(std::string& o, double x, double y, double z) {
  o += "{\"x\":";
  number(o, x);
  o += ",\"y\":";
  number(o, y);
  o += ",\"z\":";
  number(o, z);
  o += '}';
}
void vec3(std::string& o, const Vector3& v) {
  vec3(o, v.x(), v.y(), v.z());
}
void quat(std::string& o, const Quaternion& q) {
  o += "{\"x\":";
  number(o, q.x());
  o += ",\"y\":";
  number(o, q.y());
  o += ",\"z\":";
  number(o, q.z());
  o += ",\"w\":";
  number(o, q.w());
  o += '}';
}
void pose(std::string& o, const Isometry3& T) {
  o += "{\"position\":";
  vec3(o, T.translation());
  o += ",\"orientation\":";
  quat(o, Quaternion(T.linear()).normalized());
  o += '}';
}
void color(std::string& o, const Color& c) {
  o += "{\"r\":";
  number(o, c.r);
  o += ",\"g\":";
  number(o, c.g);
  o += ",\"b\":";
  number(o, c.b);
  o += ",\"a\":";
  number(o, c.a);
  o += '}';
}
void points(std::string& o, const std::vector<Vector3>& ps) {
  o += '[';
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) o += ',';
    vec3(o, ps[i]);
  }
  o += ']';
}
// A line primitive (0 LINE_STRIP, 1 LINE_LOOP, 2 LINE_LIST) in its entity's frame.
void line(std::string& o, int type, const std::vector<Vector3>& ps, double thickness,
          const Color& c) {
  o += "{\"type\":" + std::to_string(type) + ",\"pose\":";
  pose(o, Isometry3::Identity());
  o += ",\"thickness\":";
  number(o, thickness);
  o += ",\"scale_invariant\":false,\"points\":";
  points(o, ps);
  o += ",\"color\":";
  color(o, c);
  o += ",\"colors\":[],\"indices\":[]}";
}
void sphere(std::string& o, const Isometry3& T, double diameter, const Color& c) {
  o += "{\"pose\":";
  pose(o, T);
  o += ",\"size\":";
  vec3(o, diameter, diameter, diameter);
  o += ",\"color\":";
  color(o, c);
  o += '}';
}
Isometry3 at(const Vector3& p) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = p;
  return T;
}
// One SceneEntity in the world frame; body() appends its primitive arrays (",\"lines\":[...]").
template <class Body>
std::string sceneUpdate(std::uint64_t t, const std::string& id, const std::string& frame_id,
                        bool frame_locked, Body body) {
  std::string o = "{\"deletions\":[],\"entities\":[{\"timestamp\":";
  time(o, t);
  o += ",\"frame_id\":";
  io::appendJsonString(o, frame_id);
  o += ",\"id\":";
  io::appendJsonString(o, id);
  o += ",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":";
  o += frame_locked ? "true" : "false";
  o += ",\"metadata\":[]";
  std::string cubes, spheres, cylinders, lines;
  body(cubes, spheres, cylinders, lines);
  o += ",\"arrows\":[],\"cubes\":[" + cubes + "],\"spheres\":[" + spheres + "],\"cylinders\":[" +
       cylinders + "],\"lines\":[" + lines + "],\"triangles\":[],\"texts\":[],\"models\":[]}]}";
  return o;
}
void comma(std::string& s) {
  if (!s.empty()) s += ',';
}

// A foxglove.Grid of float32 fields, nx columns (x of W) by ny rows (y of W), cell (ix, iy)
// at index ix + nx iy of every field, the min corner of cell (0, 0) at corner.
std::string grid(std::uint64_t t, const Vector3& corner, double resolution, std::uint32_t nx,
                 std::uint32_t ny,
                 const std::vector<std::pair<std::string, const float*>>& fields) {
  const std::size_t stride = 4 * fields.size();
  std::vector<std::uint8_t> data(stride * nx * ny);
  for (std::size_t c = 0; c < std::size_t{nx} * ny; ++c) {
    for (std::size_t f = 0; f < fields.size(); ++f)
      std::memcpy(&data[c * stride + 4 * f], fields[f].second + c, 4);  // little-endian host
  }
  std::string o = "{\"timestamp\":";
  time(o, t);
  o += ",\"frame_id\":\"world\",\"pose\":";
  pose(o, at(corner));
  o += ",\"column_count\":" + std::to_string(nx) + ",\"cell_size\":{\"x\":";
  number(o, resolution);
  o += ",\"y\":";
  number(o, resolution);
  o += "},\"row_stride\":" + std::to_string(stride * nx) +
       ",\"cell_stride\":" + std::to_string(stride) + ",\"fields\":[";
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (f) o += ',';
    o += "{\"name\":";
    io::appendJsonString(o, fields[f].first);
    o += ",\"offset\":" + std::to_string(4 * f) + ",\"type\":7}";
  }
  o += "],\"data\":\"";
  appendBase64(o, data.data(), data.size());  // Foxglove's JSON carries bytes so
  o += "\"}";
  return o;
}

}  // namespace

FoxgloveExport::FoxgloveExport(McapWriter& writer, FoxgloveOptions options)
    : writer_(writer), options_(options) {
  frame_schema_ = writer_.addSchema("stride.fb.Frame", "flatbuffer", io::schemaBinary());
}

FoxgloveExport::~FoxgloveExport() = default;

std::uint16_t FoxgloveExport::channel(const std::string& topic, const char* schema) {
  const auto it = channels_.find(topic);
  if (it != channels_.end()) return it->second;
  std::uint16_t& schema_id = schemas_[schema];
  if (schema_id == 0) {
    const std::string_view text = std::string_view(schema) == kTransforms ? frameTransformsSchema()
                                  : std::string_view(schema) == kScene    ? sceneUpdateSchema()
                                                                          : gridSchema();
    schema_id = writer_.addSchema(
        schema, "jsonschema", {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
  }
  return channels_[topic] = writer_.addChannel(schema_id, topic, "json");
}

void FoxgloveExport::write(const std::string& topic, const char* schema, std::uint64_t t,
                           const std::string& json) {
  writer_.write(channel(topic, schema), t, json);
  ++counts_[topic];
}

// The ground truth as a grid: elevation and friction at the heightfield's nodes.
void FoxgloveExport::terrain(const fb::Terrain& tr, std::uint64_t t) {
  const std::uint32_t nx = tr.heights() ? tr.nx() : 0, ny = tr.heights() ? tr.ny() : 0;
  const fb::Vec2 origin = tr.origin() ? *tr.origin() : fb::Vec2(0.0, 0.0);
  std::vector<float> friction(std::size_t{nx} * ny, static_cast<float>(tr.friction()));
  const double r = tr.resolution();
  if (tr.friction_regions()) {
    for (const fb::FrictionRegion* region : *tr.friction_regions()) {
      if (!region->min() || !region->max()) continue;
      for (std::uint32_t iy = 0; iy < ny; ++iy) {
        for (std::uint32_t ix = 0; ix < nx; ++ix) {
          const double x = origin.x() + ix * r, y = origin.y() + iy * r;
          if (x >= region->min()->x() && x < region->max()->x() && y >= region->min()->y() &&
              y < region->max()->y())
            friction[ix + nx * iy] = static_cast<float>(region->friction());
        }
      }
    }
  }
  // Nodes become cells centred on them.
  const Vector3 corner(origin.x() - r / 2, origin.y() - r / 2, 0.0);
  write("/terrain", kGrid, t,
        grid(t, corner, r, nx, ny,
             {{"elevation", tr.heights() ? tr.heights()->data() : nullptr},
              {"friction", friction.data()}}));
}

void FoxgloveExport::elevationMap(const fb::ElevationMap& m, std::uint64_t t) {
  std::vector<std::pair<std::string, const float*>> fields;
  if (m.layers() != nullptr) {
    for (const fb::MapLayer* layer : *m.layers())
      fields.emplace_back(layer->name()->str(), layer->data() ? layer->data()->data() : nullptr);
  }
  const Vector3 corner =
      m.origin() ? Vector3(m.origin()->x(), m.origin()->y(), 0.0) : Vector3::Zero();
  write("/elevation_map", kGrid, t, grid(t, corner, m.resolution(), m.nx(), m.ny(), fields));
}

// The optimized and nominal footholds, and the correction between them.
void FoxgloveExport::footholds(const fb::Footholds& fh, std::uint64_t t) {
  write("/footholds", kScene, t,
        sceneUpdate(t, "footholds", kWorld, false,
                    [&](std::string&, std::string& spheres, std::string&, std::string& lines) {
                      if (!fh.legs()) return;
                      std::vector<Vector3> corrections;
                      for (const fb::LegFoothold* leg : *fh.legs()) {
                        if (!leg->optimized() || !leg->nominal()) continue;
                        comma(spheres);
                        sphere(spheres, at(io::toEigen(*leg->optimized())), 0.04, kFoothold);
                        comma(spheres);
                        sphere(spheres, at(io::toEigen(*leg->nominal())), 0.025, kNominal);
                        corrections.push_back(io::toEigen(*leg->nominal()));
                        corrections.push_back(io::toEigen(*leg->optimized()));
                      }
                      if (!corrections.empty()) line(lines, 2, corrections, 0.005, kNominal);
                    }));
}

void FoxgloveExport::swings(const fb::SwingTrajectories& sw, std::uint64_t t) {
  write("/swing", kScene, t,
        sceneUpdate(t, "swing", kWorld, false,
                    [&](std::string&, std::string&, std::string&, std::string& lines) {
                      if (!sw.legs()) return;
                      for (const fb::SwingTrajectory* leg : *sw.legs()) {
                        if (!leg->trajectory()) continue;
                        comma(lines);
                        line(lines, 0, samplePath(*leg->trajectory(), options_.path_dt), 0.01,
                             kSwing);
                      }
                    }));
}

// The CoM plan and its ZMP.
void FoxgloveExport::motionPlan(const fb::MotionPlan& plan, std::uint64_t t) {
  write("/com_plan", kScene, t,
        sceneUpdate(t, "com_plan", kWorld, false,
                    [&](std::string&, std::string&, std::string&, std::string& lines) {
                      if (!plan.trajectory()) return;
                      line(lines, 0, samplePath(*plan.trajectory(), options_.path_dt), 0.01,
                           kComPlan);
                      lines += ',';
                      line(lines, 0, zmpPath(plan, options_.path_dt), 0.01, kZmp);
                    }));
}

// The support polygon in force at the frame's stamp.
void FoxgloveExport::support(const fb::ContactSchedule& cs, double stamp, std::uint64_t t) {
  const fb::SupportPolygon* s = supportAt(cs.support(), stamp);
  write("/support", kScene, t,
        sceneUpdate(t, "support", kWorld, false,
                    [&](std::string&, std::string& spheres, std::string&, std::string& lines) {
                      if (!s || !s->vertices()) return;
                      std::vector<Vector3> vs;
                      for (const fb::Vec3* v : *s->vertices()) vs.push_back(io::toEigen(*v));
                      if (vs.size() == 1) {
                        sphere(spheres, at(vs[0]), 0.03, kSupport);
                      } else if (!vs.empty()) {
                        line(lines, vs.size() == 2 ? 0 : 1, vs, 0.012, kSupport);
                      }
                    }));
}

void FoxgloveExport::add(const io::Frame& f) {
  const std::uint64_t t = logTime(f.stamp());
  const std::string type(io::payloadName(f.type()));
  const std::string topic = "/frames/" + type;
  auto it = channels_.find(topic);
  if (it == channels_.end()) {
    it = channels_.emplace(topic, writer_.addChannel(frame_schema_, topic, "flatbuffer")).first;
  }
  writer_.write(it->second, t, f.buffer());
  ++counts_[topic];

  const fb::Frame& root = f.root();
  switch (f.type()) {
    case fb::Payload::RobotModel:
      robot_ = std::make_unique<RobotPoses>(*root.payload_as_RobotModel());
      collision_written_ = false;
      break;
    case fb::Payload::RobotState:
      if (robot_) robotState(*root.payload_as_RobotState(), t);
      break;
    case fb::Payload::Terrain:
      terrain(*root.payload_as_Terrain(), t);
      break;
    case fb::Payload::ElevationMap:
      elevationMap(*root.payload_as_ElevationMap(), t);
      break;
    case fb::Payload::Footholds:
      footholds(*root.payload_as_Footholds(), t);
      break;
    case fb::Payload::SwingTrajectories:
      swings(*root.payload_as_SwingTrajectories(), t);
      break;
    case fb::Payload::MotionPlan:
      motionPlan(*root.payload_as_MotionPlan(), t);
      break;
    case fb::Payload::ContactSchedule:
      support(*root.payload_as_ContactSchedule(), f.stamp(), t);
      break;
    default:
      break;
  }
}

void FoxgloveExport::robotState(const fb::RobotState& s, std::uint64_t t) {
  robot_->update(s);
  const robot::RobotModel& m = robot_->model();
  std::string o = "{\"transforms\":[";
  auto transform = [&](const std::string& parent, const std::string& child, const Isometry3& T) {
    if (o.back() != '[') o += ',';
    o += "{\"timestamp\":";
    time(o, t);
    o += ",\"parent_frame_id\":";
    io::appendJsonString(o, parent);
    o += ",\"child_frame_id\":";
    io::appendJsonString(o, child);
    o += ",\"translation\":";
    vec3(o, T.translation());
    o += ",\"rotation\":";
    quat(o, Quaternion(T.linear()).normalized());
    o += '}';
  };
  for (int b = 0; b < m.numBodies(); ++b) {
    const int parent = m.body(b).parent;
    transform(parent < 0 ? kWorld : m.body(parent).name, m.body(b).name, robot_->bodyInParent(b));
  }
  for (int fi = 0; fi < m.numFrames(); ++fi) {
    const robot::Frame& fr = m.frame(fi);
    if (fr.name != m.body(fr.body).name) transform(m.body(fr.body).name, fr.name, fr.b_T_f);
  }
  o += "]}";
  write("/tf", kTransforms, t, o);

  if (collision_written_) return;
  collision_written_ = true;
  // One entity per link with shapes, locked to the link's frame (moved by /tf).
  std::map<int, std::vector<const robot::CollisionShape*>> by_frame;
  for (const robot::CollisionShape& shape : m.collisionShapes())
    by_frame[shape.frame].push_back(&shape);
  std::string update = "{\"deletions\":[],\"entities\":[";
  bool first = true;
  for (const auto& frame_shapes : by_frame) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const int frame = frame_shapes.first;
    const std::vector<const robot::CollisionShape*>& shapes = frame_shapes.second;
    const std::string& name = m.frame(frame).name;
    std::string one = sceneUpdate(
        t, "collision/" + name, name, true,
        [&](std::string& cubes, std::string& spheres, std::string& cylinders, std::string&) {
          for (const robot::CollisionShape* sh : shapes) {
            std::string* out = sh->type == robot::ShapeType::kBox      ? &cubes
                               : sh->type == robot::ShapeType::kSphere ? &spheres
                                                                       : &cylinders;
            comma(*out);
            *out += "{\"pose\":";
            pose(*out, sh->f_T_shape);
            *out += ",\"size\":";
            vec3(*out, sh->size);
            if (sh->type == robot::ShapeType::kCylinder)
              *out += ",\"bottom_scale\":1,\"top_scale\":1";
            *out += ",\"color\":";
            color(*out, kRobot);
            *out += '}';
          }
        });
    // Take the entity out of its one-entity update.
    const std::size_t begin = one.find("[{") + 1, end = one.rfind("]}");
    if (!first) update += ',';
    first = false;
    update += one.substr(begin, end - begin);
  }
  update += "]}";
  write("/robot/collision", kScene, t, update);
}

}  // namespace stride::viz
