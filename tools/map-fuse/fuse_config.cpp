#include "map-fuse/fuse_config.hpp"

#include "common/config_file.hpp"

namespace stride::mapfuse {

void readConfig(const std::string& path, FuseSettings& settings) {
  tool::YamlSection root = tool::loadConfig(path);

  tool::YamlSection f = root.section("fusion");
  map::FusionConfig& fc = settings.fusion;
  f.read("mahalanobis_threshold", fc.mahalanobis_threshold);
  f.read("multi_height_noise", fc.multi_height_noise);
  f.read("process_noise", fc.process_noise);
  f.read("min_variance", fc.min_variance);
  f.read("max_variance", fc.max_variance);
  f.read("bound_sigma", fc.bound_sigma);
  f.finish();

  tool::YamlSection c = root.section("filter");
  map::CloudFilterConfig& cc = settings.filter;
  c.read("min_range", cc.min_range);
  c.read("max_range", cc.max_range);
  c.read("crop_box", cc.crop_box);
  c.read("box_min", cc.box_min);
  c.read("box_max", cc.box_max);
  c.read("voxel_size", cc.voxel_size);
  c.read("outlier_radius", cc.outlier_radius);
  c.read("outlier_min_neighbors", cc.outlier_min_neighbors);
  c.finish();

  tool::YamlSection r = root.section("self_filter");
  r.read("padding", settings.self_filter.padding);
  r.finish();

  root.finish();
}

}  // namespace stride::mapfuse
