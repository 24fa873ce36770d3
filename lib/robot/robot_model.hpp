#pragma once
// RobotModel: the fixed description of a floating-base robot built once from its URDF (and the
// optional robot config) and then shared read-only by every stage: the kinematic tree of rigid
// bodies (fixed joints merged), their inertias, the joints and their limits, the legs with their
// hips and feet. It holds no state; the algorithms take it with a workspace (kinematics.hpp,
// dynamics_workspace.hpp). Build it with loadRobotModel() (urdf_loader.hpp).
//
// Indexing: body 0 is the floating base; body i > 0 is moved by joint i - 1, whose coordinate is
// q_j(i - 1) and whose velocity is u(6 + i - 1). Bodies are in depth-first order with the legs
// first, in the order LF, RF, LH, RH (then any other legs, then the joints of no leg), so each
// leg's joints are contiguous. Frames: every URDF link, including the merged ones (feet,
// sensors), is a frame fixed to one body. Collision shapes: each link's URDF <collision>
// primitives, kept in their link's and body's frames (collisionShapes()).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/robot/robot_parameters.hpp"

namespace stride::robot {

class RobotModelAssembler;

inline constexpr int kNqBase = 7;  // base position (3) + orientation quaternion w, x, y, z (4)

enum class JointType { kRevolute, kPrismatic };

// A rigid body: one URDF link with every link hanging from it by fixed joints merged in.
struct Body {
  std::string name;  // the URDF link whose frame is the body frame
  int parent = -1;   // parent body index; -1 for the base
  // The joint from the parent (not used for the base). The body frame is the joint frame: at
  // q = 0 it sits at p_T_j in the parent body frame; a revolute joint then rotates it by q about
  // `axis`, a prismatic one shifts it by q along `axis`.
  std::string joint_name;
  JointType joint_type = JointType::kRevolute;
  Matrix3 p_R_j = Matrix3::Identity();
  Vector3 p_p_j = Vector3::Zero();
  Vector3 axis = Vector3::UnitZ();  // unit, in the body (= joint) frame
  // Inertia of all merged links, in the body frame.
  double mass = 0.0;                // kg
  Vector3 com = Vector3::Zero();    // centre of mass, m
  Matrix3 I_com = Matrix3::Zero();  // rotational inertia about the centre of mass, kg m^2
};

// A URDF link as a frame fixed to a body.
struct Frame {
  std::string name;
  int body = 0;
  Isometry3 b_T_f = Isometry3::Identity();  // the link frame in its body's frame
};

// A primitive of a link's URDF <collision>, fixed to a body like the link's frame (fixed joints
// merged as the inertias are). Meshes are not kept: the example robots use primitives only, and
// a mesh would need a mesh reader lib/robot does not have.
enum class ShapeType { kBox, kCylinder, kSphere };

struct CollisionShape {
  ShapeType type = ShapeType::kBox;
  int body = 0;   // the body the shape moves with
  int frame = 0;  // the URDF link it was given in (a frame of `body`)
  // The shape frame (the <collision><origin>) in the link frame and in the body frame
  // (b_T_shape = b_T_f · f_T_shape). A box is centred on the shape frame's origin with its edges
  // along the axes, a cylinder is centred there along z, a sphere is centred there.
  Isometry3 f_T_shape = Isometry3::Identity();
  Isometry3 b_T_shape = Isometry3::Identity();
  // Edge lengths of the shape's bounding box in the shape frame, m: box (x, y, z),
  // cylinder (2 r, 2 r, length), sphere (2 r, 2 r, 2 r).
  Vector3 size = Vector3::Zero();
  double radius() const { return 0.5 * size.x(); }  // cylinder and sphere
};

struct Leg {
  std::string name;       // LF, RF, LH, RH (or the config's name for other legs)
  std::string foot_link;  // the URDF link whose origin is the foot point
  int foot_frame = 0;
  int foot_body = 0;
  Vector3 foot_offset = Vector3::Zero();  // foot point in the foot body's frame, m
  double foot_radius = 0.0;  // radius of the foot link's collision sphere at its origin, 0 if none
  std::vector<int> joints;   // joint indices from the hip to the foot
  std::vector<int> bodies;   // the bodies those joints move, same order
  Vector3 b_p_hip = Vector3::Zero();  // the hip (first leg joint's origin) in the base frame, m
};

class RobotModel {
 public:
  const std::string& name() const { return name_; }

  int numBodies() const { return static_cast<int>(bodies_.size()); }
  int numJoints() const { return numBodies() - 1; }
  int nq() const { return kNqBase + numJoints(); }   // size of the configuration q
  int nv() const { return kDofBase + numJoints(); }  // size of the generalized velocity u
  int numLegs() const { return static_cast<int>(legs_.size()); }
  int numFrames() const { return static_cast<int>(frames_.size()); }

  const Body& body(int i) const { return bodies_[i]; }
  const Frame& frame(int i) const { return frames_[i]; }
  const Leg& leg(int i) const { return legs_[i]; }
  // Every collision shape, grouped by body in body order (within a body, in URDF link and
  // <collision> order); or those of one body.
  std::span<const CollisionShape> collisionShapes() const { return shapes_; }
  std::span<const CollisionShape> collisionShapes(int body) const {
    return std::span<const CollisionShape>(shapes_).subspan(
        shape_begin_[body], shape_begin_[body + 1] - shape_begin_[body]);
  }
  const std::string& jointName(int j) const { return bodies_[j + 1].joint_name; }

  // Index by name, or -1 when there is none.
  int findJoint(std::string_view name) const;
  int findFrame(std::string_view name) const;
  int findLeg(std::string_view name) const;

  // Per joint, indexed like q_j.
  const VectorX& jointLowerLimits() const { return q_min_; }  // rad or m (-inf if none)
  const VectorX& jointUpperLimits() const { return q_max_; }  // rad or m (+inf if none)
  const VectorX& velocityLimits() const { return v_max_; }    // rad/s or m/s (+inf if none)
  const VectorX& torqueLimits() const { return tau_max_; }    // N m or N (+inf if none)
  // The nominal stance, inside the limits: the config's for the legs it gives, derived for the
  // others (robot_parameters.hpp); joints of no leg at 0 clamped into their limits.
  const VectorX& nominalJointPositions() const { return q_nominal_; }
  // Every robot-dependent parameter with its source (robot_parameters.hpp).
  const RobotParameters& parameters() const { return parameters_; }

  double totalMass() const { return total_mass_; }
  // Hip-to-foot distance limits of Eq. 4.22, m.
  double legExtensionMin() const { return d_min_; }
  double legExtensionMax() const { return d_max_; }
  double frictionCoefficient() const { return mu_; }

 private:
  friend class RobotModelAssembler;  // urdf_loader.cpp
  friend void applyParameterEntries(RobotModel& model, const std::vector<ParameterEntry>& entries);
  RobotModel() = default;

  std::string name_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  std::vector<Leg> legs_;
  std::vector<CollisionShape> shapes_;
  std::vector<int> shape_begin_;  // shapes of body i: [shape_begin_[i], shape_begin_[i + 1])
  VectorX q_min_, q_max_, v_max_, tau_max_, q_nominal_;
  double total_mass_ = 0.0;
  double d_min_ = 0.0;
  double d_max_ = 0.0;
  double mu_ = 0.0;
  RobotParameters parameters_;
};

}  // namespace stride::robot
