#include "stride/sim/sensor_mount.hpp"

#include <cmath>
#include <limits>

#include "stride/robot/robot_model.hpp"

namespace stride::sim {

Isometry3 forwardLookingOpticalFrame(const Vector3& position, double pitch) {
  const double c = std::cos(pitch), s = std::sin(pitch);
  const Vector3 z(c, 0.0, -s);      // optical axis: forward and down
  const Vector3 x(0.0, -1.0, 0.0);  // image right: the robot's right
  Isometry3 T = Isometry3::Identity();
  T.linear() << x, z.cross(x), z;  // y = z × x: image down
  T.translation() = position;
  return T;
}

SensorMount defaultSensorMount(const robot::RobotModel& model) {
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 hi = -lo;
  for (const robot::CollisionShape& shape : model.collisionShapes(0)) {
    const Vector3 half = 0.5 * shape.size;
    for (int i = 0; i < 8; ++i) {
      const Vector3 corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                           (i & 4 ? 1 : -1) * half.z());
      const Vector3 p = shape.b_T_shape * corner;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!(lo.x() <= hi.x())) {  // no collision shape on the base: the hips' box, at z = 0
    lo = hi = Vector3::Zero();
    for (int l = 0; l < model.numLegs(); ++l) {
      lo = lo.cwiseMin(model.leg(l).b_p_hip);
      hi = hi.cwiseMax(model.leg(l).b_p_hip);
    }
    lo.z() = hi.z() = 0.0;
  }
  SensorMount mount;
  mount.link = model.body(0).name;
  mount.link_T_sensor = forwardLookingOpticalFrame(
      Vector3(hi.x(), 0.5 * (lo.y() + hi.y()), 0.5 * (lo.z() + hi.z())), kDefaultMountPitch);
  return mount;
}

}  // namespace stride::sim
