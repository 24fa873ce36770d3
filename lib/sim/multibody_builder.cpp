#include "stride/sim/multibody_builder.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "stride/robot/detail/urdf_document.hpp"

namespace stride::sim {
namespace {

using robot::detail::toIsometry;

// Large enough never to clip a robot's velocities (Bullet clamps every coordinate to 100).
constexpr double kMaxCoordinateVelocity = 1e6;

btVector3 toBt(const Vector3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
btQuaternion toBt(const Quaternion& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
Vector3 fromBt(const btVector3& v) {
  return Vector3(v.x(), v.y(), v.z());
}
Quaternion fromBt(const btQuaternion& q) {
  return Quaternion(q.w(), q.x(), q.y(), q.z());
}

btTransform toBt(const Isometry3& T) {
  return btTransform(toBt(Quaternion(T.linear())), toBt(Vector3(T.translation())));
}
Isometry3 fromBt(const btTransform& T) {
  Isometry3 out = Isometry3::Identity();
  out.linear() = fromBt(T.getRotation()).normalized().toRotationMatrix();
  out.translation() = fromBt(T.getOrigin());
  return out;
}

urdf::ModelInterfaceSharedPtr parse(std::string_view urdf_text) {
  robot::detail::UrdfDocument document = robot::detail::parseUrdfDocument(urdf_text);
  if (!document.model) throw std::invalid_argument("multibody builder: URDF: " + document.messages);
  return document.model;
}

// The link's centre-of-mass frame along its principal axes, where Bullet wants the link frame.
struct PrincipalInertia {
  double mass = 0.0;
  Vector3 diagonal = Vector3::Zero();
  Isometry3 link_T_com = Isometry3::Identity();
};

PrincipalInertia principalInertia(const urdf::Link& link) {
  PrincipalInertia out;
  if (!link.inertial || !(link.inertial->mass > 0.0)) return out;
  const urdf::Inertial& in = *link.inertial;
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(I);
  Matrix3 V = eig.eigenvectors();
  if (V.determinant() < 0.0) V.col(2) = -V.col(2);  // a rotation, not a reflection
  out.mass = in.mass;
  out.diagonal = eig.eigenvalues();
  out.link_T_com = toIsometry(in.origin);
  out.link_T_com.linear() = out.link_T_com.linear() * V;
  return out;
}

struct Node {
  urdf::LinkConstSharedPtr link;
  urdf::JointConstSharedPtr joint;  // from the parent; null for the base
  int parent = -1;                  // Bullet index of the parent, -1 the base
};

}  // namespace

struct MultiBody::Impl {
  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<MultiBodyLink> links;
  std::vector<MultiBodyJoint> joints;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  btMultiBodyDynamicsWorld* world = nullptr;
};

MultiBody::MultiBody() : impl_(std::make_unique<Impl>()) {}

MultiBody::~MultiBody() {
  if (impl_ && impl_->world) removeFromWorld(*impl_->world);
}

btMultiBody& MultiBody::body() {
  return *impl_->mb;
}
const btMultiBody& MultiBody::body() const {
  return *impl_->mb;
}
const std::vector<MultiBodyLink>& MultiBody::links() const {
  return impl_->links;
}
const std::vector<MultiBodyJoint>& MultiBody::joints() const {
  return impl_->joints;
}

int MultiBody::findLink(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->links.size(); ++i) {
    if (impl_->links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int MultiBody::findJoint(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    if (impl_->joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void MultiBody::setBaseState(const Position3& w_p_b, const Quaternion& w_q_b, const Vector3& w_v_b,
                             const Vector3& w_omega_b) {
  const Isometry3 b_T_com = impl_->links.front().com_T_link.inverse();
  const Matrix3 w_R_b = w_q_b.normalized().toRotationMatrix();
  const Vector3 w_c = w_R_b * b_T_com.translation();  // base origin -> base CoM
  btMultiBody& mb = *impl_->mb;
  mb.setBasePos(toBt(Vector3(w_p_b + w_c)));
  mb.setWorldToBaseRot(toBt(Quaternion(w_R_b * b_T_com.linear())).inverse());
  mb.setBaseOmega(toBt(w_omega_b));
  mb.setBaseVel(toBt(Vector3(w_v_b + w_omega_b.cross(w_c))));
}

void MultiBody::getBaseState(Position3& w_p_b, Quaternion& w_q_b, Vector3& w_v_b,
                             Vector3& w_omega_b) const {
  const Isometry3 com_T_b = impl_->links.front().com_T_link;
  const btMultiBody& mb = *impl_->mb;
  const Matrix3 w_R_com = fromBt(mb.getWorldToBaseRot().inverse()).normalized().toRotationMatrix();
  const Matrix3 w_R_b = w_R_com * com_T_b.linear();
  const Vector3 w_c = -(w_R_com * com_T_b.translation());  // base origin -> base CoM
  w_q_b = Quaternion(w_R_b);
  w_p_b = fromBt(mb.getBasePos()) - w_c;
  w_omega_b = fromBt(mb.getBaseOmega());
  w_v_b = fromBt(mb.getBaseVel()) - w_omega_b.cross(w_c);
}

void MultiBody::setJointState(int joint, double q, double qd) {
  const int link = impl_->joints.at(joint).link;
  impl_->mb->setJointPos(link, q);
  impl_->mb->setJointVel(link, qd);
}

double MultiBody::jointPosition(int joint) const {
  return impl_->mb->getJointPos(impl_->joints.at(joint).link);
}

double MultiBody::jointVelocity(int joint) const {
  return impl_->mb->getJointVel(impl_->joints.at(joint).link);
}

void MultiBody::updateLinkTransforms() {
  impl_->mb->forwardKinematics(impl_->scratch_q, impl_->scratch_v);
  impl_->mb->updateCollisionObjectWorldTransforms(impl_->scratch_q, impl_->scratch_v);
}

Isometry3 MultiBody::linkPose(int link) const {
  const MultiBodyLink& l = impl_->links.at(link);
  const btTransform w_T_com = l.index < 0 ? impl_->mb->getBaseWorldTransform()
                                          : impl_->mb->getLink(l.index).m_cachedWorldTransform;
  return fromBt(w_T_com) * l.com_T_link;
}

void MultiBody::addToWorld(btMultiBodyDynamicsWorld& world) {
  if (impl_->world) throw std::logic_error("MultiBody::addToWorld: already in a world");
  world.addMultiBody(impl_->mb.get());
  for (auto& collider : impl_->colliders) {
    world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                             btBroadphaseProxy::AllFilter);
  }
  impl_->world = &world;
}

void MultiBody::removeFromWorld(btMultiBodyDynamicsWorld& world) {
  for (auto& collider : impl_->colliders) world.removeCollisionObject(collider.get());
  world.removeMultiBody(impl_->mb.get());
  impl_->world = nullptr;
}

namespace {

// The links depth-first from root, so a parent's Bullet index is always below its children's.
std::vector<Node> depthFirst(const urdf::ModelInterface& model, urdf::LinkConstSharedPtr root) {
  std::vector<Node> ordered{{root, nullptr, -1}};
  struct Item {
    urdf::LinkConstSharedPtr link;
    urdf::JointConstSharedPtr joint;
    int parent;
  };
  std::vector<Item> todo;
  for (auto it = root->child_joints.rbegin(); it != root->child_joints.rend(); ++it) {
    todo.push_back({model.getLink((*it)->child_link_name), *it, -1});
  }
  while (!todo.empty()) {
    const Item item = todo.back();
    todo.pop_back();
    const int index = static_cast<int>(ordered.size()) - 1;  // Bullet index of this link
    ordered.push_back({item.link, item.joint, item.parent});
    for (auto it = item.link->child_joints.rbegin(); it != item.link->child_joints.rend(); ++it) {
      todo.push_back({model.getLink((*it)->child_link_name), *it, index});
    }
  }
  return ordered;
}

// Link i of the btMultiBody and its joint from the parent (a movable one is added to joints).
void setupLink(btMultiBody& mb, int i, const Node& node, const PrincipalInertia& child,
               const PrincipalInertia& parent, std::vector<MultiBodyJoint>& joints) {
  const urdf::Joint& joint = *node.joint;
  // Joint frame in the parent's CoM frame; the child link frame is the joint frame.
  const Isometry3 pcom_T_j =
      parent.link_T_com.inverse() * toIsometry(joint.parent_to_joint_origin_transform);
  const Matrix3 pcom_R_ccom = pcom_T_j.linear() * child.link_T_com.linear();
  const btQuaternion rot_parent_to_this = toBt(Quaternion(pcom_R_ccom.transpose()));
  const btVector3 parent_com_to_pivot = toBt(Vector3(pcom_T_j.translation()));
  const btVector3 pivot_to_com =
      toBt(Vector3(child.link_T_com.linear().transpose() * child.link_T_com.translation()));
  const Vector3 axis = Vector3(joint.axis.x, joint.axis.y, joint.axis.z);
  const btVector3 axis_com = toBt(Vector3(child.link_T_com.linear().transpose() *
                                          (axis.norm() > 0 ? axis.normalized() : axis)));
  const btScalar mass = child.mass;
  const btVector3 diag = toBt(child.diagonal);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      mb.setupRevolute(i, mass, diag, node.parent, rot_parent_to_this, axis_com,
                       parent_com_to_pivot, pivot_to_com, true);
      break;
    case urdf::Joint::PRISMATIC:
      mb.setupPrismatic(i, mass, diag, node.parent, rot_parent_to_this, axis_com,
                        parent_com_to_pivot, pivot_to_com, true);
      break;
    case urdf::Joint::FIXED:
      mb.setupFixed(i, mass, diag, node.parent, rot_parent_to_this, parent_com_to_pivot,
                    pivot_to_com);
      break;
    default:
      throw std::invalid_argument("multibody builder: joint '" + joint.name +
                                  "' is floating or planar, which is not supported");
  }
  if (joint.type != urdf::Joint::FIXED) {
    MultiBodyJoint j;
    j.name = joint.name;
    j.link = i;
    j.prismatic = joint.type == urdf::Joint::PRISMATIC;
    if (joint.limits) {
      j.lower = joint.limits->lower;
      j.upper = joint.limits->upper;
      j.effort = joint.limits->effort;
      j.velocity = joint.limits->velocity;
    }
    joints.push_back(j);
  }
}

// One URDF collision primitive as a Bullet shape (meshes are refused).
std::unique_ptr<btCollisionShape> collisionShape(const urdf::Geometry& geometry,
                                                 const std::string& link_name) {
  switch (geometry.type) {
    case urdf::Geometry::SPHERE:
      return std::make_unique<btSphereShape>(static_cast<const urdf::Sphere&>(geometry).radius);
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return std::make_unique<btBoxShape>(btVector3(box.dim.x / 2, box.dim.y / 2, box.dim.z / 2));
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(geometry);
      return std::make_unique<btCylinderShapeZ>(btVector3(cyl.radius, cyl.radius, cyl.length / 2));
    }
    default:
      throw std::invalid_argument("multibody builder: link '" + link_name +
                                  "' has mesh collision geometry; use primitives");
  }
}

// A collider per link with collision geometry: the link's primitives in one compound shape.
void addColliders(btMultiBody& mb, const std::vector<Node>& ordered,
                  const std::vector<MultiBodyLink>& links, const MultiBodyOptions& options,
                  std::vector<std::unique_ptr<btCollisionShape>>& shapes,
                  std::vector<std::unique_ptr<btMultiBodyLinkCollider>>& colliders) {
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    const urdf::Link& link = *ordered[k].link;
    if (link.collision_array.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      std::unique_ptr<btCollisionShape> shape = collisionShape(*collision->geometry, link.name);
      const Isometry3 com_T_shape = links[k].com_T_link * toIsometry(collision->origin);
      compound->addChildShape(toBt(com_T_shape), shape.get());
      shapes.push_back(std::move(shape));
    }
    const int index = links[k].index;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, index);
    collider->setCollisionShape(compound.get());
    collider->setFriction(options.friction);
    collider->setRestitution(options.restitution);
    if (index < 0) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(index).m_collider = collider.get();
    }
    shapes.push_back(std::move(compound));
    colliders.push_back(std::move(collider));
  }
}

}  // namespace

std::unique_ptr<MultiBody> buildMultiBody(std::string_view urdf_text,
                                          const MultiBodyOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = parse(urdf_text);
  urdf::LinkConstSharedPtr root = model->getRoot();
  // A massless root attached by a floating joint only places the robot in a world.
  if (!root->inertial && root->child_joints.size() == 1 &&
      root->child_joints.front()->type == urdf::Joint::FLOATING) {
    root = model->getLink(root->child_joints.front()->child_link_name);
  }
  const std::vector<Node> ordered = depthFirst(*model, root);

  auto result = std::unique_ptr<MultiBody>(new MultiBody());
  MultiBody::Impl& impl = *result->impl_;
  const int num_links = static_cast<int>(ordered.size()) - 1;
  std::vector<PrincipalInertia> inertia;
  for (const Node& node : ordered) inertia.push_back(principalInertia(*node.link));

  impl.mb = std::make_unique<btMultiBody>(num_links, inertia[0].mass, toBt(inertia[0].diagonal),
                                          /*fixedBase=*/false, /*canSleep=*/false);
  impl.links.push_back({root->name, -1, inertia[0].mass, inertia[0].link_T_com.inverse()});
  for (int i = 0; i < num_links; ++i) {
    const Node& node = ordered[i + 1];
    const PrincipalInertia& child = inertia[i + 1];
    setupLink(*impl.mb, i, node, child, inertia[node.parent + 1], impl.joints);
    impl.links.push_back({node.link->name, i, child.mass, child.link_T_com.inverse()});
  }
  impl.mb->finalizeMultiDof();

  btMultiBody& mb = *impl.mb;
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setMaxCoordinateVelocity(kMaxCoordinateVelocity);
  mb.setUseGyroTerm(true);
  mb.setCanSleep(false);
  mb.setHasSelfCollision(options.self_collision);

  if (options.colliders)
    addColliders(mb, ordered, impl.links, options, impl.shapes, impl.colliders);
  result->updateLinkTransforms();
  return result;
}

}  // namespace stride::sim
