#pragma once
// Builds a Bullet btMultiBody (floating base) from URDF text: the articulated body `simulate`
// steps, and the independent reference lib/robot's dynamics are tested against. It reads the URDF
// with urdfdom itself and keeps every link as a Bullet link (fixed joints become Bullet fixed
// links), so it shares no code with lib/robot's model.
//
// Bullet puts each link frame at the link's centre of mass along its principal axes of inertia
// (its inertia is diagonal there); MultiBodyLink::com_T_link says where the URDF link frame sits
// in that frame, and the state setters/getters below speak URDF frames.
//
// Bullet's traps handled here: btMultiBody's default 0.04 linear and angular damping
// is set to zero; the coordinate-velocity clamp (100 by default) is lifted; sleeping is off; the
// gyroscopic term stays on. No joint motors are created (Bullet's own URDF importer adds velocity
// motors that resist torque control; this builder never does), so joint torques act directly.
// Bullet has no gravity of its own in btMultiBody: the dynamics world adds m g to every link each
// step (btMultiBodyDynamicsWorld::applyGravity).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "stride/common/types.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace stride::sim {

struct MultiBodyOptions {
  bool colliders = true;        // link colliders from the URDF <collision> primitives
  bool self_collision = false;  // collisions between links of the robot
  double friction = 0.8;        // collider friction coefficient
  double restitution = 0.0;
};

// One URDF link in the btMultiBody.
struct MultiBodyLink {
  std::string name;
  int index = -1;                                // Bullet link index, -1 for the base
  double mass = 0.0;                             // kg
  Isometry3 com_T_link = Isometry3::Identity();  // URDF link frame in Bullet's (CoM) link frame
};

// One movable URDF joint: the Bullet link it moves.
struct MultiBodyJoint {
  std::string name;
  int link = 0;  // Bullet link index
  bool prismatic = false;
  double lower = 0.0, upper = 0.0, effort = 0.0, velocity = 0.0;  // URDF <limit>
};

class MultiBody {
 public:
  ~MultiBody();
  MultiBody(const MultiBody&) = delete;
  MultiBody& operator=(const MultiBody&) = delete;

  btMultiBody& body();
  const btMultiBody& body() const;
  const std::vector<MultiBodyLink>& links() const;    // every URDF link, the base first
  const std::vector<MultiBodyJoint>& joints() const;  // movable joints in Bullet link order
  int findLink(std::string_view name) const;          // index into links(), -1 if none
  int findJoint(std::string_view name) const;         // index into joints(), -1 if none

  // State of the URDF base link frame: pose, linear velocity of its origin and angular velocity,
  // all in the world frame.
  void setBaseState(const Position3& w_p_b, const Quaternion& w_q_b, const Vector3& w_v_b,
                    const Vector3& w_omega_b);
  void getBaseState(Position3& w_p_b, Quaternion& w_q_b, Vector3& w_v_b, Vector3& w_omega_b) const;
  void setJointState(int joint, double q, double qd);
  double jointPosition(int joint) const;
  double jointVelocity(int joint) const;

  // Recomputes Bullet's cached link transforms (and colliders') from the current state.
  void updateLinkTransforms();
  // World pose of a URDF link frame (index into links()); after updateLinkTransforms.
  Isometry3 linkPose(int link) const;

  // Adds the multibody, its colliders and nothing else to the world; the world must outlive it
  // or removeFromWorld must be called first.
  void addToWorld(btMultiBodyDynamicsWorld& world);
  void removeFromWorld(btMultiBodyDynamicsWorld& world);

 private:
  friend std::unique_ptr<MultiBody> buildMultiBody(std::string_view, const MultiBodyOptions&);
  MultiBody();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws std::invalid_argument for a URDF it cannot build (unparsable, unsupported joint types,
// mesh collision geometry).
std::unique_ptr<MultiBody> buildMultiBody(std::string_view urdf_text,
                                          const MultiBodyOptions& options = {});

}  // namespace stride::sim
