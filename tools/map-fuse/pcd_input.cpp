#include "map-fuse/pcd_input.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "common/tool.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/map/sensor_noise_model.hpp"

namespace stride::mapfuse {

// The PointCloud frame of a PCD file: its points as they are (the file's frame is the sensor
// frame S), the sensor pose from --sensor-pose or else the file's VIEWPOINT.
flatbuffers::Offset<fb::PointCloud> pcdCloud(flatbuffers::FlatBufferBuilder& fbb,
                                             const map::PcdCloud& pcd, const PcdFlags& flags) {
  Isometry3 w_T_s = pcd.viewpoint;
  if (!flags.sensor_pose.empty()) {
    const auto& p = flags.sensor_pose;
    w_T_s = Isometry3::Identity();
    w_T_s.linear() = Quaternion(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
    w_T_s.translation() = Vector3(p[0], p[1], p[2]);
  }
  map::SensorNoiseModel n;
  if (!flags.noise.empty()) n = {flags.noise[0], flags.noise[1], flags.noise[2], flags.noise[3]};
  const auto sensor = fbb.CreateString("pcd");
  const auto points =
      fbb.CreateVector(pcd.points.data(), static_cast<std::size_t>(pcd.points.size()));
  const auto noise = fb::CreateSensorNoise(fbb, n.a, n.b, n.c, n.k);
  const fb::Pose pose = io::toFb(w_T_s);
  return fb::CreatePointCloud(fbb, sensor, &pose, 0, points, noise);
}

// --pcd FILE: its flags checked, the file read; no stream is read then.
map::PcdCloud readPcd(const PcdFlags& flags) {
  map::PcdCloud cloud;
  if (!flags.sensor_pose.empty()) {
    const auto& p = flags.sensor_pose;
    const double norm = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5] + p[6] * p[6]);
    if (!(norm > 1e-9) || !std::isfinite(norm) || !std::isfinite(p[0] + p[1] + p[2])) {
      throw tool::UsageError("--sensor-pose: needs a finite position and a non-zero quaternion");
    }
  }
  for (double v : flags.noise) {
    if (!std::isfinite(v)) throw tool::UsageError("--noise: values must be finite");
  }
  std::ifstream readable(flags.file);
  if (!readable) {
    throw tool::ToolError(tool::kExitNoInput,
                          "cannot read " + flags.file + ": " + std::strerror(errno));
  }
  try {
    cloud = map::readPcdFile(flags.file);
  } catch (const std::runtime_error& e) {
    throw tool::ToolError(tool::kExitDataError, e.what());
  }
  // No stream is read in this mode: the loop sees an empty input and the frames are
  // written at its end.
  const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null < 0 || ::dup2(null, 0) < 0) {
    throw tool::ToolError(tool::kExitSoftware, "cannot open /dev/null");
  }
  ::close(null);
  return cloud;
}

}  // namespace stride::mapfuse
