#include "stride/robot/urdf_loader.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "stride/robot/detail/urdf_document.hpp"
#include "stride/robot/robot_config.hpp"
#include "stride/robot/robot_error.hpp"

namespace stride::robot {
namespace {

using detail::toIsometry;
using Kind = RobotModelError::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(Kind kind, const std::string& message) {
  throw RobotModelError(kind, "robot model: " + message);
}

[[noreturn]] void failConfig(const std::string& message) {
  throw RobotModelError(Kind::kInvalidConfig, "robot config: " + message);
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

urdf::ModelInterfaceSharedPtr parseUrdf(std::string_view urdf_text) {
  detail::UrdfDocument document = detail::parseUrdfDocument(urdf_text);
  if (document.model) return document.model;
  std::string message = document.messages;
  if (message.empty()) message = "not a URDF document";
  // Every link having a parent means the joints close a loop.
  const Kind kind =
      message.find("No root link") != std::string::npos ? Kind::kLoop : Kind::kInvalidUrdf;
  fail(kind, "URDF: " + message);
}

// A body before ordering: a link moved by a joint (or the root) plus the links fixed to it.
struct RawBody {
  int parent = -1;
  urdf::JointConstSharedPtr joint;                                    // null for the root
  std::vector<std::pair<urdf::LinkConstSharedPtr, Isometry3>> links;  // b_T_link, root link first
  std::vector<int> children;
  int rank = std::numeric_limits<int>::max();  // earliest leg through this body
};

class TreeBuilder {
 public:
  explicit TreeBuilder(const urdf::ModelInterface& model) : model_(model) {}

  std::vector<RawBody> build(const urdf::LinkConstSharedPtr& root) {
    bodies_.clear();
    bodies_.emplace_back();
    addLink(root, 0, Isometry3::Identity());
    return std::move(bodies_);
  }

 private:
  void addLink(const urdf::LinkConstSharedPtr& link, int body, const Isometry3& b_T_link) {
    bodies_[body].links.emplace_back(link, b_T_link);
    for (const auto& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      const Isometry3 link_T_joint = toIsometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          addLink(child, body, b_T_link * link_T_joint);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          const int index = static_cast<int>(bodies_.size());
          bodies_.emplace_back();
          bodies_[index].parent = body;
          bodies_[index].joint = joint;
          bodies_[body].children.push_back(index);
          addLink(child, index, Isometry3::Identity());
          break;
        }
        default:
          fail(Kind::kUnsupportedJoint,
               "joint " + quoted(joint->name) +
                   " is floating, planar or of unknown type; only revolute, continuous, "
                   "prismatic and fixed joints are supported below the root");
      }
    }
  }

  const urdf::ModelInterface& model_;
  std::vector<RawBody> bodies_;
};

void checkTree(const urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_joint;
  for (const auto& [name, joint] : model.joints_) {
    auto [it, inserted] = parent_joint.emplace(joint->child_link_name, name);
    if (!inserted) {
      fail(Kind::kLoop, "link " + quoted(joint->child_link_name) + " is the child of joints " +
                            quoted(it->second) + " and " + quoted(name) +
                            ": the URDF describes a loop, not a tree");
    }
  }
  std::set<std::string> reached;
  std::vector<urdf::LinkConstSharedPtr> stack{model.getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (!reached.insert(link->name).second) continue;
    for (const auto& joint : link->child_joints)
      stack.push_back(model.getLink(joint->child_link_name));
  }
  if (reached.size() != model.links_.size()) {
    std::string missing;
    for (const auto& [name, link] : model.links_) {
      if (!reached.count(name)) missing += (missing.empty() ? "" : ", ") + quoted(name);
    }
    fail(Kind::kLoop, "links " + missing + " are not reachable from the root link " +
                          quoted(model.getRoot()->name) + ": their joints form a closed loop");
  }
}

// The root is normally the base. A massless root whose only joint is floating is a "world"
// link placing the robot, not part of it.
urdf::LinkConstSharedPtr baseLink(const urdf::ModelInterface& model) {
  urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root->inertial && root->child_joints.size() == 1 &&
      root->child_joints.front()->type == urdf::Joint::FLOATING) {
    root = model.getLink(root->child_joints.front()->child_link_name);
  }
  return root;
}

std::string bodyDescription(const RawBody& body) {
  const std::string& link = body.links.front().first->name;
  if (!body.joint) return "the base link " + quoted(link);
  return "link " + quoted(link) + " (moved by joint " + quoted(body.joint->name) + ")";
}

struct MergedInertia {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3 I_com = Matrix3::Zero();
};

// Sum of the links' inertias in the body frame (parallel-axis theorem about the merged CoM).
MergedInertia mergeInertia(const RawBody& body) {
  struct Part {
    double m;
    Vector3 c;
    Matrix3 I;
  };
  std::vector<Part> parts;
  for (const auto& [link, b_T_link] : body.links) {
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    if (!std::isfinite(in.mass) || in.mass < 0.0) {
      fail(Kind::kZeroMass, "link " + quoted(link->name) + " has a negative or invalid mass");
    }
    Matrix3 I_local;
    I_local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Isometry3 b_T_inertial = b_T_link * toIsometry(in.origin);
    const Matrix3& R = b_T_inertial.linear();
    parts.push_back({in.mass, b_T_inertial.translation(), R * I_local * R.transpose()});
  }
  if (parts.empty()) {
    fail(Kind::kMissingInertia, bodyDescription(body) +
                                    " has no <inertial>, nor does any link fixed to it; every "
                                    "moving body needs a mass and an inertia");
  }
  MergedInertia out;
  for (const Part& p : parts) {
    out.mass += p.m;
    out.com += p.m * p.c;
  }
  if (!(out.mass > 0.0)) {
    fail(Kind::kZeroMass,
         bodyDescription(body) + " has zero mass; every moving body needs a positive mass");
  }
  out.com /= out.mass;
  for (const Part& p : parts) {
    const Vector3 d = p.c - out.com;
    out.I_com += p.I + p.m * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(out.I_com, Eigen::EigenvaluesOnly);
  if (!(eig.eigenvalues().minCoeff() > 1e-12 * std::max(1.0, eig.eigenvalues().maxCoeff()))) {
    fail(Kind::kInvalidInertia,
         bodyDescription(body) + " has an inertia tensor that is not positive definite");
  }
  return out;
}

// --- legs --------------------------------------------------------------------------------------

constexpr std::array<const char*, 4> kCanonicalLegs = {"LF", "RF", "LH", "RH"};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool isFootName(const std::string& name) {
  const std::string u = upper(name);
  return endsWith(u, "FOOT") || endsWith(u, "TOE");
}

// The canonical leg a name refers to through one of its tokens (split at non-alphanumerics).
std::optional<std::string> legToken(const std::string& name) {
  static const std::map<std::string, std::string> kTokens = {
      {"LF", "LF"}, {"RF", "RF"}, {"LH", "LH"}, {"RH", "RH"}, {"FL", "LF"},
      {"FR", "RF"}, {"RL", "LH"}, {"RR", "RH"}, {"HL", "LH"}, {"HR", "RH"}};
  std::string token;
  for (std::size_t i = 0; i <= name.size(); ++i) {
    const bool alnum = i < name.size() && std::isalnum(static_cast<unsigned char>(name[i]));
    if (alnum) {
      token += name[i];
      continue;
    }
    if (!token.empty()) {
      const auto it = kTokens.find(upper(token));
      if (it != kTokens.end()) return it->second;
    }
    token.clear();
  }
  return std::nullopt;
}

int canonicalRank(const std::string& leg) {
  for (std::size_t i = 0; i < kCanonicalLegs.size(); ++i) {
    if (leg == kCanonicalLegs[i]) return static_cast<int>(i);
  }
  return static_cast<int>(kCanonicalLegs.size());
}

struct RawLeg {
  std::string name;
  std::string foot_link;
  int raw_body = 0;
  std::vector<int> chain;  // raw bodies from the foot body up to (not including) the base
};

struct LinkLocation {
  int body;
  Isometry3 b_T_link;
};

std::vector<int> chainOf(const std::vector<RawBody>& bodies, int body) {
  std::vector<int> chain;
  for (int b = body; b > 0; b = bodies[b].parent) chain.push_back(b);
  return chain;
}

std::vector<RawLeg> legsFromConfig(const RobotConfig& config, const std::vector<RawBody>& bodies,
                                   const std::map<std::string, LinkLocation>& where) {
  std::vector<RawLeg> legs;
  std::set<std::string> names;
  for (const auto& entry : config.legs) {
    if (!names.insert(entry.name).second) {
      failConfig("names leg " + quoted(entry.name) + " twice");
    }
    const auto it = where.find(entry.foot_link);
    if (it == where.end()) {
      failConfig("the foot of leg " + quoted(entry.name) + ", " + quoted(entry.foot_link) +
                 ", is not a link of the URDF");
    }
    legs.push_back(
        {entry.name, entry.foot_link, it->second.body, chainOf(bodies, it->second.body)});
  }
  return legs;
}

// The first leg token met walking from the foot up to the base.
std::optional<std::string> tokenAlongChain(const RawLeg& leg, const std::vector<RawBody>& bodies) {
  if (auto t = legToken(leg.foot_link)) return t;
  for (int b : leg.chain) {
    for (const auto& [link, b_T_link] : bodies[b].links) {
      if (auto t = legToken(link->name)) return t;
    }
    if (auto t = legToken(bodies[b].joint->name)) return t;
  }
  return std::nullopt;
}

std::vector<RawLeg> detectLegs(const std::vector<RawBody>& bodies,
                               const std::map<std::string, LinkLocation>& where) {
  std::vector<RawLeg> legs;
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    for (const auto& [link, b_T_link] : bodies[b].links) {
      if (isFootName(link->name)) legs.push_back({"", link->name, b, chainOf(bodies, b)});
    }
  }
  // A foot whose name doesn't say which leg it is on: name it from its chain, or if no foot
  // says, by the quadrant of its hip (x forward, y left) when that is unambiguous.
  std::vector<std::optional<std::string>> tokens;
  bool any_token = false;
  for (const RawLeg& leg : legs) {
    tokens.push_back(tokenAlongChain(leg, bodies));
    any_token = any_token || tokens.back().has_value();
  }
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (tokens[i]) {
      legs[i].name = *tokens[i];
    } else if (!any_token && legs.size() == kCanonicalLegs.size() && !legs[i].chain.empty()) {
      const urdf::Joint& hip = *bodies[legs[i].chain.back()].joint;
      const Vector3 p = (where.at(hip.parent_link_name).b_T_link *
                         toIsometry(hip.parent_to_joint_origin_transform))
                            .translation();
      legs[i].name = p.x() >= 0 ? (p.y() >= 0 ? "LF" : "RF") : (p.y() >= 0 ? "LH" : "RH");
    } else {
      fail(Kind::kNoLegs, "cannot tell which leg foot " + quoted(legs[i].foot_link) +
                              " belongs to; name the legs in a robot config");
    }
  }
  for (std::size_t i = 0; i < legs.size(); ++i) {
    for (std::size_t k = i + 1; k < legs.size(); ++k) {
      if (legs[i].name == legs[k].name) {
        fail(Kind::kNoLegs, "feet " + quoted(legs[i].foot_link) + " and " +
                                quoted(legs[k].foot_link) + " both look like leg " + legs[i].name +
                                "; name the legs in a robot config");
      }
    }
  }
  // Joints named for a leg that has no foot.
  std::map<std::string, std::string> footless;  // leg -> its joints
  for (const RawBody& body : bodies) {
    if (!body.joint) continue;
    const auto token = legToken(body.joint->name);
    if (!token) continue;
    const bool found =
        std::any_of(legs.begin(), legs.end(), [&](const RawLeg& l) { return l.name == *token; });
    if (!found) footless[*token] += (footless[*token].empty() ? "" : ", ") + body.joint->name;
  }
  if (!footless.empty()) {
    const auto& [leg, joints] = *footless.begin();
    fail(Kind::kLegWithoutFoot, "leg " + leg + " (joints " + joints +
                                    ") has no foot: no link below them has a name ending in foot "
                                    "or toe; name it in the URDF or in a robot config");
  }
  if (legs.empty()) {
    fail(Kind::kNoLegs,
         "no feet found: no link name ends in foot or toe; name the legs in a robot config "
         "(legs: {LF: {foot: <link>}, ...})");
  }
  return legs;
}

double footRadius(const urdf::Link& link) {
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    if (collision->geometry->type != urdf::Geometry::SPHERE) continue;
    if (toIsometry(collision->origin).translation().norm() > 1e-9) continue;
    return static_cast<const urdf::Sphere&>(*collision->geometry).radius;
  }
  return 0.0;
}

// The link's <collision> primitives in its body's frame. urdfdom (3.1) knows box, cylinder,
// sphere and mesh; meshes are skipped (no mesh reader here, and the example robots have none).
void appendCollisionShapes(const urdf::Link& link, int body, int frame, const Isometry3& b_T_link,
                           std::vector<CollisionShape>& out) {
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    CollisionShape shape;
    shape.body = body;
    shape.frame = frame;
    shape.f_T_shape = toIsometry(collision->origin);
    shape.b_T_shape = b_T_link * shape.f_T_shape;
    const urdf::Geometry& g = *collision->geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
        shape.type = ShapeType::kBox;
        shape.size = Vector3(d.x, d.y, d.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        shape.type = ShapeType::kCylinder;
        shape.size = Vector3(2.0 * c.radius, 2.0 * c.radius, c.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double r = static_cast<const urdf::Sphere&>(g).radius;
        shape.type = ShapeType::kSphere;
        shape.size = Vector3::Constant(2.0 * r);
        break;
      }
      default:
        continue;  // mesh
    }
    if (!shape.size.allFinite() || (shape.size.array() < 0.0).any()) {
      fail(Kind::kInvalidUrdf,
           "link " + quoted(link.name) + " has a collision shape of negative or invalid size");
    }
    out.push_back(shape);
  }
}

}  // namespace

class RobotModelAssembler {
 public:
  static RobotModel assemble(std::string_view urdf_text, std::string_view config_text) {
    const RobotConfig config = parseRobotConfig(config_text);
    const urdf::ModelInterfaceSharedPtr urdf = parseUrdf(urdf_text);
    checkTree(*urdf);
    std::vector<RawBody> raw = TreeBuilder(*urdf).build(baseLink(*urdf));

    std::vector<MergedInertia> inertia;
    for (const RawBody& body : raw) inertia.push_back(mergeInertia(body));

    std::map<std::string, LinkLocation> where;
    for (int b = 0; b < static_cast<int>(raw.size()); ++b) {
      for (const auto& [link, b_T_link] : raw[b].links) where[link->name] = {b, b_T_link};
    }
    const std::vector<RawLeg> legs = orderedLegs(config, raw, where);
    const std::vector<int> order = bodyOrder(raw);
    std::vector<int> index_of(raw.size());
    for (int i = 0; i < static_cast<int>(order.size()); ++i) index_of[order[i]] = i;

    RobotModel model;
    model.name_ = urdf->getName();
    const int nb = static_cast<int>(order.size());
    const int nj = nb - 1;
    model.q_min_ = VectorX::Constant(nj, -kInf);
    model.q_max_ = VectorX::Constant(nj, kInf);
    model.v_max_ = VectorX::Constant(nj, kInf);
    model.tau_max_ = VectorX::Constant(nj, kInf);
    for (int i = 0; i < nb; ++i) {
      const RawBody& rb = raw[order[i]];
      model.bodies_.push_back(body(rb, i, inertia[order[i]], index_of, where, model));
      model.shape_begin_.push_back(static_cast<int>(model.shapes_.size()));
      for (const auto& [link, b_T_link] : rb.links) {
        model.frames_.push_back({link->name, i, b_T_link});
        appendCollisionShapes(*link, i, model.numFrames() - 1, b_T_link, model.shapes_);
      }
      model.total_mass_ += inertia[order[i]].mass;
    }
    model.shape_begin_.push_back(static_cast<int>(model.shapes_.size()));
    addLegs(*urdf, legs, index_of, model);

    applyConfig(config, model);
    model.parameters_ = resolveRobotParameters(model, config);
    for (int l = 0; l < model.numLegs(); ++l) {
      const Leg& leg = model.legs_[l];
      for (std::size_t k = 0; k < leg.joints.size(); ++k) {
        model.q_nominal_(leg.joints[k]) = model.parameters_.legs[l].nominal_joints(k);
      }
    }
    return model;
  }

 private:
  // The legs (from the config's names or detected), each with a joint, in the canonical order
  // LF, RF, LH, RH; every body's rank is the first leg through it.
  static std::vector<RawLeg> orderedLegs(const RobotConfig& config, std::vector<RawBody>& raw,
                                         const std::map<std::string, LinkLocation>& where) {
    std::vector<RawLeg> legs =
        config.legs.empty() ? detectLegs(raw, where) : legsFromConfig(config, raw, where);
    for (const RawLeg& leg : legs) {
      if (leg.chain.empty()) {
        fail(Kind::kNoLegs, "foot " + quoted(leg.foot_link) + " of leg " + leg.name +
                                " is fixed to the base: a leg needs at least one joint");
      }
    }
    std::stable_sort(legs.begin(), legs.end(), [](const RawLeg& a, const RawLeg& b) {
      return canonicalRank(a.name) < canonicalRank(b.name);
    });
    for (int l = 0; l < static_cast<int>(legs.size()); ++l) {
      for (int b : legs[l].chain) raw[b].rank = std::min(raw[b].rank, l);
    }
    return legs;
  }

  // Depth-first order, children sorted by the earliest leg through them: legs come first and
  // each leg's joints are contiguous.
  static std::vector<int> bodyOrder(const std::vector<RawBody>& raw) {
    std::vector<int> order;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      order.push_back(b);
      std::vector<int> children = raw[b].children;
      std::stable_sort(children.begin(), children.end(),
                       [&](int x, int y) { return raw[x].rank < raw[y].rank; });
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
    return order;
  }

  // Body i of the model and its joint's limits (into model's limit vectors).
  static Body body(const RawBody& rb, int i, const MergedInertia& inertia,
                   const std::vector<int>& index_of,
                   const std::map<std::string, LinkLocation>& where, RobotModel& model) {
    Body body;
    body.name = rb.links.front().first->name;
    body.parent = rb.parent < 0 ? -1 : index_of[rb.parent];
    body.mass = inertia.mass;
    body.com = inertia.com;
    body.I_com = inertia.I_com;
    if (!rb.joint) return body;
    const urdf::Joint& joint = *rb.joint;
    body.joint_name = joint.name;
    body.joint_type =
        joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    // The joint origin is given in the parent link's frame, which may be merged into the
    // parent body.
    const std::string& parent_link = joint.parent_link_name;
    const Isometry3 p_T_j =
        where.at(parent_link).b_T_link * toIsometry(joint.parent_to_joint_origin_transform);
    body.p_R_j = p_T_j.linear();
    body.p_p_j = p_T_j.translation();
    const Vector3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-12)) {
      fail(Kind::kUnsupportedJoint, "joint " + quoted(joint.name) + " has a zero axis");
    }
    body.axis = axis.normalized();
    const int j = i - 1;
    if (joint.limits) {
      if (joint.type != urdf::Joint::CONTINUOUS) {
        model.q_min_(j) = joint.limits->lower;
        model.q_max_(j) = joint.limits->upper;
      }
      // URDF requires effort and velocity; 0 is read as "not given".
      if (joint.limits->velocity > 0) model.v_max_(j) = joint.limits->velocity;
      if (joint.limits->effort > 0) model.tau_max_(j) = joint.limits->effort;
    }
    return body;
  }

  static void addLegs(const urdf::ModelInterface& urdf, const std::vector<RawLeg>& legs,
                      const std::vector<int>& index_of, RobotModel& model) {
    for (const RawLeg& raw_leg : legs) {
      Leg leg;
      leg.name = raw_leg.name;
      leg.foot_link = raw_leg.foot_link;
      leg.foot_frame = model.findFrame(raw_leg.foot_link);
      leg.foot_body = index_of[raw_leg.raw_body];
      leg.foot_offset = model.frames_[leg.foot_frame].b_T_f.translation();
      leg.foot_radius = footRadius(*urdf.getLink(raw_leg.foot_link));
      for (int b : raw_leg.chain) leg.bodies.push_back(index_of[b]);
      std::sort(leg.bodies.begin(), leg.bodies.end());
      for (int b : leg.bodies) leg.joints.push_back(b - 1);
      leg.b_p_hip = model.bodies_[leg.bodies.front()].p_p_j;
      model.legs_.push_back(std::move(leg));
    }
  }

  static void applyConfig(const RobotConfig& config, RobotModel& model) {
    const int nj = model.numJoints();
    if (config.default_torque_limit) model.tau_max_.setConstant(*config.default_torque_limit);
    for (const auto& [joint, limit] : config.torque_limits) {
      const int j = model.findJoint(joint);
      if (j < 0) {
        failConfig("torque_limits names " + quoted(joint) + ", not a joint of the URDF");
      }
      model.tau_max_(j) = limit;
    }

    model.q_nominal_ = VectorX::Zero(nj);
    for (int j = 0; j < nj; ++j) {
      model.q_nominal_(j) = std::clamp(0.0, model.q_min_(j), model.q_max_(j));
    }
    for (const auto& [leg_name, q] : config.nominal_stance) {
      const int l = model.findLeg(leg_name);
      if (l < 0) {
        failConfig("nominal_stance names leg " + quoted(leg_name) +
                   ", which the robot "
                   "doesn't have");
      }
      const Leg& leg = model.legs_[l];
      if (q.size() != leg.joints.size()) {
        failConfig("nominal_stance." + leg_name + " gives " + std::to_string(q.size()) +
                   " joint positions, the leg has " + std::to_string(leg.joints.size()));
      }
      for (std::size_t k = 0; k < q.size(); ++k) {
        const int j = leg.joints[k];
        if (q[k] < model.q_min_(j) || q[k] > model.q_max_(j)) {
          failConfig("nominal_stance." + leg_name + " puts joint " + quoted(model.jointName(j)) +
                     " outside its limits");
        }
        model.q_nominal_(j) = q[k];
      }
    }

    // Default extension limits from the shortest leg's length: the sum of the distances between
    // consecutive joint origins and the foot (an upper bound on the hip-to-foot distance).
    double shortest = kInf;
    for (const Leg& leg : model.legs_) {
      double length = 0.0;
      for (std::size_t k = 1; k < leg.bodies.size(); ++k) {
        length += model.bodies_[leg.bodies[k]].p_p_j.norm();
      }
      length += leg.foot_offset.norm();
      shortest = std::min(shortest, length);
    }
    model.d_max_ = config.d_max.value_or(kDefaultExtensionMaxFraction * shortest);
    model.d_min_ = config.d_min.value_or(
        std::min(kDefaultExtensionMinFraction * shortest, 0.5 * model.d_max_));
    if (model.d_min_ >= model.d_max_) {
      failConfig("leg_extension.d_min must be below d_max");
    }
    model.mu_ = config.friction_coefficient.value_or(kDefaultFrictionCoefficient);
  }
};

RobotModel loadRobotModel(std::string_view urdf_text, std::string_view config_text) {
  return RobotModelAssembler::assemble(urdf_text, config_text);
}

}  // namespace stride::robot
