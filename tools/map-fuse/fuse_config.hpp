#pragma once
// map-fuse --config FILE: the fusion, cloud-filter and self-filter parameters of lib/map
// (FusionConfig, CloudFilterConfig, SelfFilterConfig) from YAML, every key optional, every default
// as in lib/map and map-fuse(1):
//
//   fusion:  {mahalanobis_threshold, multi_height_noise, process_noise, min_variance,
//             max_variance, bound_sigma}
//   filter:  {min_range, max_range, crop_box, box_min: [x, y, z], box_max: [x, y, z],
//             voxel_size, outlier_radius, outlier_min_neighbors}
//   self_filter: {padding}
#include <string>

#include "map-fuse/map_fuser.hpp"

namespace stride::mapfuse {

// Reads the file into settings (keys absent from the file keep their values). Throws
// ToolError(66) when the file can't be read and UsageError on an unknown key or a wrong type.
void readConfig(const std::string& path, FuseSettings& settings);

}  // namespace stride::mapfuse
