#include "map-score/score_config.hpp"

#include "common/config_file.hpp"

namespace stride::mapscore {

void readConfig(const std::string& path, map::ProcessingConfig& config) {
  tool::YamlSection root = tool::loadConfig(path);
  root.read("submap_length_x", config.submap_length_x);
  root.read("submap_length_y", config.submap_length_y);
  root.read("normal_radius", config.normal_radius);

  tool::YamlSection in = root.section("inpaint");
  map::InpaintConfig& ic = config.inpaint;
  std::string method = ic.method == map::InpaintMethod::kTelea ? "telea" : "navier_stokes";
  in.read("method", method);
  if (method == "telea") {
    ic.method = map::InpaintMethod::kTelea;
  } else if (method == "navier_stokes") {
    ic.method = map::InpaintMethod::kNavierStokes;
  } else {
    in.fail("method", "expected navier_stokes or telea, got '" + method + "'");
  }
  in.read("radius", ic.radius);
  in.read("max_distance", ic.max_distance);
  in.read("fill_open_holes", ic.fill_open_holes);
  in.finish();

  tool::YamlSection sc = root.section("score");
  map::ScoreConfig& s = config.score;
  sc.read("slope_weight", s.slope_weight);
  sc.read("slope_critical", s.slope_critical);
  sc.read("curvature_weight", s.curvature_weight);
  sc.read("curvature_critical", s.curvature_critical);
  sc.read("roughness_weight", s.roughness_weight);
  sc.read("roughness_critical", s.roughness_critical);
  sc.read("uncertainty_weight", s.uncertainty_weight);
  sc.read("uncertainty_critical", s.uncertainty_critical);
  sc.read("unknown_uncertainty", s.unknown_uncertainty);
  sc.read("threshold", s.threshold);
  sc.finish();

  root.finish();
}

}  // namespace stride::mapscore
