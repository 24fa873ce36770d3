#include "record_view.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "stride/io/eigen_view.hpp"
#include "stride/io/json_writer.hpp"
#include "stride/io/number_format.hpp"
#include "stride/viz/scene.hpp"

namespace stride::viz {

namespace assets {
extern const char kViewJs[];
extern const char kViewCss[];
}  // namespace assets

namespace {

// Millimetre-rounded coordinates keep the page small; the viewer needs no more.
void coordinate(std::string& o, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::isfinite(v) ? std::round(v * 1000.0) / 1000.0 : 0.0);
  o += buf;
}
void flat(std::string& o, const std::vector<Vector3>& points) {
  o += '[';
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (i || c) o += ',';
      coordinate(o, points[i](c));
    }
  }
  o += ']';
}
void floats(std::string& o, const std::vector<float>& v) {
  o += '"';
  appendBase64(o, v.data(), v.size() * sizeof(float));
  o += '"';
}
// Keeps a frame of a kind when it is at least `period` after the last one kept.
struct Decimator {
  double period;
  double last = -1e300;
  bool keep(double t) {
    if (t < last + period - 1e-9) return false;
    last = t;
    return true;
  }
};

}  // namespace

struct RecordView::Impl {
  ViewOptions options;
  std::unique_ptr<RobotPoses> robot;
  std::vector<int> shape_frames;  // URDF frames with collision shapes, in page order
  std::string robot_json;         // frames and shapes
  std::vector<double> times;
  std::vector<float> poses, bases;
  std::string terrain, footholds, swing, plans, support, maps;
  Decimator d_robot{0}, d_footholds{0}, d_swing{0}, d_plans{0}, d_support{0}, d_maps{0};

  static void item(std::string& list, double t, const std::string& body) {
    if (!list.empty()) list += ',';
    list += "{\"t\":";
    io::appendNumber(list, t);
    list += body;
    list += '}';
  }

  void robotModel(const fb::RobotModel& m) {
    robot = std::make_unique<RobotPoses>(m);
    const robot::RobotModel& model = robot->model();
    std::map<int, int> page_index;
    shape_frames.clear();
    std::string shapes;
    for (const robot::CollisionShape& s : model.collisionShapes()) {
      auto [it, added] = page_index.emplace(s.frame, static_cast<int>(shape_frames.size()));
      if (added) shape_frames.push_back(s.frame);
      if (!shapes.empty()) shapes += ',';
      shapes += "{\"frame\":" + std::to_string(it->second) + ",\"type\":\"";
      shapes += s.type == robot::ShapeType::kBox      ? "box"
                : s.type == robot::ShapeType::kSphere ? "sphere"
                                                      : "cylinder";
      shapes += "\",\"size\":[";
      for (int c = 0; c < 3; ++c) {
        if (c) shapes += ',';
        io::appendNumber(shapes, s.size(c));
      }
      const Quaternion q(s.f_T_shape.linear());
      shapes += "],\"pose\":[";
      const double pose[7] = {s.f_T_shape.translation().x(),
                              s.f_T_shape.translation().y(),
                              s.f_T_shape.translation().z(),
                              q.x(),
                              q.y(),
                              q.z(),
                              q.w()};
      for (int c = 0; c < 7; ++c) {
        if (c) shapes += ',';
        io::appendNumber(shapes, pose[c]);
      }
      shapes += "]}";
    }
    std::string frames;
    for (int f : shape_frames) {
      if (!frames.empty()) frames += ',';
      io::appendJsonString(frames, model.frame(f).name);
    }
    robot_json = "\"name\":";
    io::appendJsonString(robot_json, model.name());
    robot_json += ",\"frames\":[" + frames + "],\"shapes\":[" + shapes + "]";
    times.clear();
    poses.clear();
    bases.clear();
  }

  void robotState(double t, const fb::RobotState& s) {
    if (!robot || !d_robot.keep(t)) return;
    robot->update(s);
    times.push_back(t);
    for (int f : shape_frames) {
      const Isometry3 T = robot->frame(f);
      const Quaternion q = Quaternion(T.linear()).normalized();
      for (double v : {T.translation().x(), T.translation().y(), T.translation().z(), q.x(), q.y(),
                       q.z(), q.w()})
        poses.push_back(static_cast<float>(v));
    }
    const Vector3 base = robot->body(0).translation();
    for (int c = 0; c < 3; ++c) bases.push_back(static_cast<float>(base(c)));
  }

  void terrainFrame(const fb::Terrain& tr) {
    if (!tr.heights() || !tr.origin() || tr.nx() < 2 || tr.ny() < 2) return;
    const std::size_t nodes = std::size_t{tr.nx()} * tr.ny();
    std::uint32_t k = 1;
    while (nodes / (std::size_t{k} * k) > options.terrain_nodes) ++k;
    const std::uint32_t nx = (tr.nx() - 1) / k + 1, ny = (tr.ny() - 1) / k + 1;
    std::vector<float> h;
    h.reserve(std::size_t{nx} * ny);
    for (std::uint32_t iy = 0; iy < ny; ++iy)
      for (std::uint32_t ix = 0; ix < nx; ++ix)
        h.push_back(tr.heights()->Get(ix * k + tr.nx() * iy * k));
    terrain = "{\"nx\":" + std::to_string(nx) + ",\"ny\":" + std::to_string(ny) + ",\"origin\":[";
    io::appendNumber(terrain, tr.origin()->x());
    terrain += ',';
    io::appendNumber(terrain, tr.origin()->y());
    terrain += "],\"resolution\":";
    io::appendNumber(terrain, tr.resolution() * k);
    terrain += ",\"heights\":";
    floats(terrain, h);
    terrain += '}';
  }

  void add(const io::Frame& f) {
    const double t = f.stamp();
    const fb::Frame& root = f.root();
    switch (f.type()) {
      case fb::Payload::RobotModel:
        robotModel(*root.payload_as_RobotModel());
        break;
      case fb::Payload::RobotState:
        robotState(t, *root.payload_as_RobotState());
        break;
      case fb::Payload::Terrain:
        terrainFrame(*root.payload_as_Terrain());
        break;
      case fb::Payload::Footholds: {
        const fb::Footholds& fh = *root.payload_as_Footholds();
        if (!fh.legs() || !d_footholds.keep(t)) break;
        std::vector<Vector3> optimized, nominal;
        for (const fb::LegFoothold* leg : *fh.legs()) {
          if (leg->optimized()) optimized.push_back(io::toEigen(*leg->optimized()));
          if (leg->nominal()) nominal.push_back(io::toEigen(*leg->nominal()));
        }
        std::string body = ",\"optimized\":";
        flat(body, optimized);
        body += ",\"nominal\":";
        flat(body, nominal);
        item(footholds, t, body);
        break;
      }
      case fb::Payload::SwingTrajectories: {
        const fb::SwingTrajectories& sw = *root.payload_as_SwingTrajectories();
        if (!d_swing.keep(t)) break;
        std::string body = ",\"paths\":[";
        bool first = true;
        if (sw.legs()) {
          for (const fb::SwingTrajectory* leg : *sw.legs()) {
            if (!leg->trajectory()) continue;
            if (!first) body += ',';
            first = false;
            flat(body, samplePath(*leg->trajectory(), options.path_dt));
          }
        }
        item(swing, t, body + "]");
        break;
      }
      case fb::Payload::MotionPlan: {
        const fb::MotionPlan& plan = *root.payload_as_MotionPlan();
        if (!plan.trajectory() || !d_plans.keep(t)) break;
        std::string body = ",\"com\":";
        flat(body, samplePath(*plan.trajectory(), options.path_dt));
        body += ",\"zmp\":";
        flat(body, zmpPath(plan, options.path_dt));
        item(plans, t, body);
        break;
      }
      case fb::Payload::ContactSchedule: {
        const fb::ContactSchedule& cs = *root.payload_as_ContactSchedule();
        if (!d_support.keep(t)) break;
        std::vector<Vector3> vs;
        if (const fb::SupportPolygon* s = supportAt(cs.support(), t); s && s->vertices())
          for (const fb::Vec3* v : *s->vertices()) vs.push_back(io::toEigen(*v));
        std::string body = ",\"v\":";
        flat(body, vs);
        item(support, t, body);
        break;
      }
      case fb::Payload::ElevationMap: {
        const fb::ElevationMap& m = *root.payload_as_ElevationMap();
        if (!m.layers() || !m.origin() || !d_maps.keep(t)) break;
        std::string body =
            ",\"nx\":" + std::to_string(m.nx()) + ",\"ny\":" + std::to_string(m.ny());
        body += ",\"origin\":[";
        io::appendNumber(body, m.origin()->x());
        body += ',';
        io::appendNumber(body, m.origin()->y());
        body += "],\"resolution\":";
        io::appendNumber(body, m.resolution());
        body += ",\"layers\":{";
        bool first = true;
        for (const fb::MapLayer* layer : *m.layers()) {
          if (!layer->name() || !layer->data()) continue;
          if (!first) body += ',';
          first = false;
          io::appendJsonString(body, layer->name()->string_view());
          body += ":\"";
          appendBase64(body, layer->data()->data(), layer->data()->size() * sizeof(float));
          body += '"';
        }
        item(maps, t, body + "}");
        break;
      }
      default:
        break;
    }
  }
};

RecordView::RecordView(ViewOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  const double period = options.rate > 0 ? 1.0 / options.rate : 0.0;
  impl_->d_robot.period = impl_->d_footholds.period = impl_->d_swing.period = period;
  impl_->d_plans.period = impl_->d_support.period = period;
  impl_->d_maps.period = options.map_rate > 0 ? 1.0 / options.map_rate : 0.0;
}

RecordView::~RecordView() = default;

void RecordView::add(const io::Frame& frame) {
  impl_->add(frame);
}

std::string RecordView::data() const {
  const Impl& m = *impl_;
  std::string o = "{\"robot\":";
  if (m.robot) {
    std::string t;
    for (std::size_t i = 0; i < m.times.size(); ++i) {
      if (i) t += ',';
      io::appendNumber(t, m.times[i]);
    }
    o += "{" + m.robot_json + ",\"t\":[" + t + "],\"poses\":";
    floats(o, m.poses);
    o += ",\"base\":";
    floats(o, m.bases);
    o += '}';
  } else {
    o += "null";
  }
  o += ",\"terrain\":" + (m.terrain.empty() ? std::string("null") : m.terrain);
  o += ",\"footholds\":[" + m.footholds + "],\"swing\":[" + m.swing + "],\"plans\":[" + m.plans +
       "],\"support\":[" + m.support + "],\"maps\":[" + m.maps + "]}";
  return o;
}

namespace {

// Text inside <script>: "</script" (any case) would end the element early; "<\/" means the
// same in JSON and JavaScript strings, where it can only occur.
std::string scriptText(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && s.size() - i >= 8 && s[i + 1] == '/') {
      std::string tag(s.substr(i + 2, 6));
      for (char& c : tag) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (tag == "script") {
        o += "<\\/";
        ++i;
        continue;
      }
    }
    o += s[i];
  }
  return o;
}

std::string htmlText(std::string_view s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

}  // namespace

std::string RecordView::page(std::string_view title, std::string_view three_js,
                             std::string_view orbit_controls_js) const {
  std::string o =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      // Nothing may load from anywhere: the page is the whole replay.
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src "
      "'unsafe-inline'; style-src 'unsafe-inline'\">\n<title>";
  o += htmlText(title);
  o += "</title>\n<style>";
  o += assets::kViewCss;
  o += "</style></head>\n<body>\n<div id=\"view\"></div>\n<div id=\"bar\">\n"
       "<div id=\"time\"><button id=\"play\">play</button>\n"
       "<label>speed <select id=\"speed\"><option>0.1</option><option>0.25</option>"
       "<option>0.5</option><option selected>1</option><option>2</option><option>4</option>"
       "</select></label>\n<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" step=\"1\" "
       "value=\"0\"><span id=\"clock\"></span></div>\n<div id=\"legend\">";
  const char* toggles[][3] = {{"terrain", "terrain", "#8a8f80"},
                              {"robot", "robot", "#d03088"},
                              {"footholds", "footholds", "#20d040"},
                              {"swing", "swing paths", "#ff9a00"},
                              {"com_plan", "CoM plan, ZMP", "#3366ff"},
                              {"support", "support polygon", "#ffe020"},
                              {"elevation_map", "elevation map", "#2a9df4"}};
  for (const auto& t : toggles) {
    o += std::string("<label><input type=\"checkbox\" id=\"show-") + t[0] +
         "\" checked><i style=\"background:" + t[2] + "\"></i>" + t[1] + "</label> ";
  }
  o += "<label>layer <select id=\"layer\"></select></label> <span id=\"range\"></span> "
       "<label><input type=\"checkbox\" id=\"follow\" checked>follow the robot</label></div>\n"
       "</div>\n<script type=\"application/json\" id=\"stride-data\">";
  o += scriptText(data());
  o += "</script>\n<script>";
  o += scriptText(three_js);
  o += "</script>\n<script>";
  o += scriptText(orbit_controls_js);
  o += "</script>\n<script>";
  o += scriptText(assets::kViewJs);
  o += "</script>\n</body></html>\n";
  return o;
}

}  // namespace stride::viz
