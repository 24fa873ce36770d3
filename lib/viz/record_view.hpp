#pragma once
// The page of `frames view`: one self-contained HTML file replaying a record in 3-D with
// three.js (r111): the terrain, the robot's links (its URDF collision primitives moved by the
// kinematics of each sampled RobotState), footholds, swing paths, the CoM plan and its ZMP, the
// support polygon, and the elevation maps as a coloured surface with a layer picker; a time
// slider, play/pause and speed. The frames are decimated to what a browser needs (ViewOptions).
// No I/O: the tool reads three.js and writes the page.
#include <memory>
#include <string>
#include <string_view>

#include "stride/io/frame.hpp"

namespace stride::viz {

struct ViewOptions {
  double rate = 30.0;     // robot poses, footholds, swing, plans, support per second (sim time)
  double map_rate = 1.0;  // elevation maps per second
  std::size_t terrain_nodes = 250000;  // at most this many heightfield nodes (every k-th node)
  double path_dt = 0.02;               // s between samples of swing paths, the CoM plan and its ZMP
};

class RecordView {
 public:
  explicit RecordView(ViewOptions options = {});
  ~RecordView();
  // One frame of the record, in record order. Throws std::runtime_error for a RobotModel whose
  // URDF lib/robot rejects.
  void add(const io::Frame& frame);
  // The page; three_js and orbit_controls_js are Debian's three.min.js and
  // examples/js/controls/OrbitControls.js, inlined.
  std::string page(std::string_view title, std::string_view three_js,
                   std::string_view orbit_controls_js) const;
  // The scene data the page reads (JSON), for tests.
  std::string data() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stride::viz
