#pragma once
// map-fuse --pcd FILE: a PCD file mapped instead of a stream (its PointCloud frame, then the
// ElevationMap made from it).
#include <string>
#include <vector>

#include <flatbuffers/flatbuffers.h>

#include "stride/formats/frame_generated.h"
#include "stride/map/pcd_file.hpp"

namespace stride::mapfuse {

struct PcdFlags {
  std::string file;                 // --pcd
  std::vector<double> sensor_pose;  // --sensor-pose: x, y, z, qw, qx, qy, qz
  std::vector<double> noise;        // --noise: a, b, c, k
};

// The file read after its flags are checked (a bad flag exits 64, an unreadable file 66, a
// malformed one 65); standard input is then /dev/null, so the frame loop sees no stream.
map::PcdCloud readPcd(const PcdFlags& flags);

// The PointCloud frame of a PCD file: its points as they are (the file's frame is the sensor
// frame S), the sensor pose from --sensor-pose or else the file's VIEWPOINT.
flatbuffers::Offset<fb::PointCloud> pcdCloud(flatbuffers::FlatBufferBuilder& fbb,
                                             const map::PcdCloud& pcd, const PcdFlags& flags);

}  // namespace stride::mapfuse
