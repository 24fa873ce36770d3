#include "stride/sim/world.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

#include "stride/sim/bullet_heightfield.hpp"
#include "stride/sim/heightfield.hpp"
#include "stride/sim/multibody_builder.hpp"
#include "stride/sim/sphere_heightfield_contact.hpp"
#include "stride/sim/terrain.hpp"

namespace stride::sim {
namespace {

// A joint limit joins the solver this close to the limit (rad or m), plus the way the joint
// covers in five steps.
constexpr double kLimitMargin = 0.05;
bool isSphere(const btCollisionObject& object) {
  const btCollisionShape* shape = object.getCollisionShape();
  if (shape->getShapeType() == COMPOUND_SHAPE_PROXYTYPE) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    if (compound->getNumChildShapes() != 1) return false;
    shape = compound->getChildShape(0);
  }
  return shape->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
}

// A sphere's persistent manifold keeps points of earlier steps next to the new ones (a rolling
// foot); each costs the solver three rows. As sphere_heightfield_contact.hpp does within a step,
// keep the deepest point of every group whose normals agree within 15 degrees.
void reduceSphereContacts(btPersistentManifold& manifold) {
  for (int j = manifold.getNumContacts() - 1; j >= 0; --j) {
    const btManifoldPoint& pj = manifold.getContactPoint(j);
    for (int i = 0; i < manifold.getNumContacts(); ++i) {
      if (i == j) continue;
      const btManifoldPoint& pi = manifold.getContactPoint(i);
      const bool deeper =
          pi.getDistance() < pj.getDistance() || (pi.getDistance() == pj.getDistance() && i < j);
      if (deeper && pi.m_normalWorldOnB.dot(pj.m_normalWorldOnB) > kSameContactCos) {
        manifold.removeContactPoint(j);
        break;
      }
    }
  }
}

btVector3 toBt(const Vector3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Vector3 fromBt(const btVector3& v) {
  return Vector3(v.x(), v.y(), v.z());
}

btTransform toBt(const Isometry3& T) {
  const Quaternion q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(Vector3(T.translation())));
}

Isometry3 fromBt(const btTransform& T) {
  const btQuaternion q = T.getRotation();
  Isometry3 out = Isometry3::Identity();
  out.linear() = Quaternion(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = fromBt(T.getOrigin());
  return out;
}

// The box enclosing an object's shape (its local bounding box, margins included) in W.
OrientedBox enclosingBox(const btCollisionObject& object) {
  btTransform identity;
  identity.setIdentity();
  btVector3 lo, hi;
  object.getCollisionShape()->getAabb(identity, lo, hi);
  OrientedBox box;
  box.w_T_box = fromBt(object.getWorldTransform());
  box.w_T_box.translate(fromBt(0.5 * (lo + hi)));
  box.half_extents = fromBt(0.5 * (hi - lo));
  return box;
}

// Whether p is inside the box grown by the depth sensor's slack: the objects the camera sits in,
// skipped alike by bodyBoxes and the ray query so the two never disagree.
bool boxContains(const OrientedBox& box, const Vector3& p) {
  const Vector3 local = box.w_T_box.inverse() * p;
  return (local.array().abs() <= box.half_extents.array() + DepthSensor::kBodySlack).all();
}

// btMultiBodyDynamicsWorld that sets the terrain's friction per contact point after collision
// detection, before the solver reads it.
class FrictionWorld : public btMultiBodyDynamicsWorld {
 public:
  FrictionWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                btMultiBodyConstraintSolver* solver, btCollisionConfiguration* configuration)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, configuration) {}

  const btCollisionObject* terrain_object = nullptr;
  const Terrain* terrain = nullptr;

  void performDiscreteCollisionDetection() override {
    btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
    btDispatcher* dispatcher = getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const bool terrain_is_0 = manifold->getBody0() == terrain_object;
      const bool terrain_is_1 = manifold->getBody1() == terrain_object;
      if (!terrain_is_0 && !terrain_is_1) continue;
      const btCollisionObject* other = terrain_is_0 ? manifold->getBody1() : manifold->getBody0();
      if (isSphere(*other)) reduceSphereContacts(*manifold);
      for (int j = 0; j < manifold->getNumContacts(); ++j) {
        btManifoldPoint& pt = manifold->getContactPoint(j);
        const btVector3& p = terrain_is_0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
        pt.m_combinedFriction =
            btScalar(terrain->friction(Position(p.x(), p.y())) * other->getFriction());
      }
    }
  }
};

// Bullet's closest-hit ray test over the bodies: not the terrain, nor the objects whose enclosing
// box holds the ray's origin (a camera does not see the housing it sits in).
class SkippingRayCallback : public btCollisionWorld::ClosestRayResultCallback {
 public:
  SkippingRayCallback(const btVector3& from, const btVector3& to, const Vector3& origin)
      : ClosestRayResultCallback(from, to), origin_(origin) {
    // The GJK convex cast is the more accurate of Bullet's two ray-vs-convex tests.
    m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (!ClosestRayResultCallback::needsCollision(proxy)) return false;
    const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    // The terrain is the depth sensor's own exact caster's job: skipping it here spares Bullet
    // the walk over the heightfield's cells.
    if (object->getCollisionShape()->getShapeType() == TERRAIN_SHAPE_PROXYTYPE) return false;
    return !boxContains(enclosingBox(*object), origin_);
  }

 private:
  Vector3 origin_;
};

}  // namespace

struct World::Impl : public RayQuery {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  FrictionWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<SphereHeightfieldRegistration> sphere_contacts;
  BulletHeightfieldShape terrain_shape;
  std::unique_ptr<btRigidBody> terrain_body;
  struct Box {
    std::unique_ptr<btBoxShape> shape;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<Box> boxes;
  MultiBody* robot = nullptr;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;  // always in the world
  // Joint limits are in the world only while the joint is near one: Bullet solves a limit's
  // rows every iteration even far from it, and they were half the solver's work.
  struct Limit {
    std::unique_ptr<btMultiBodyJointLimitConstraint> constraint;
    int link = 0;
    double lower = 0.0, upper = 0.0;
    bool active = false;
  };
  std::vector<Limit> limits;

  void updateLimits(double dt) {
    for (Limit& l : limits) {
      const double q = robot->body().getJointPos(l.link);
      const double qd = robot->body().getJointVel(l.link);
      // Near: within a margin that covers several steps at the current speed.
      const double margin = kLimitMargin + 5.0 * std::abs(qd) * dt;
      const bool near = q < l.lower + margin || q > l.upper - margin;
      if (near && !l.active) world.addMultiBodyConstraint(l.constraint.get());
      if (!near && l.active) world.removeMultiBodyConstraint(l.constraint.get());
      l.active = near;
    }
  }

  bool cast(const Vector3& origin, const Vector3& direction, double max_distance,
            double& distance) const override {
    const btVector3 from = toBt(origin), to = toBt(Vector3(origin + max_distance * direction));
    SkippingRayCallback cb(from, to, origin);
    world.rayTest(from, to, cb);
    if (!cb.hasHit()) return false;
    distance = cb.m_closestHitFraction * max_distance;
    return true;
  }

  ~Impl() override {
    for (auto& l : limits)
      if (l.active) world.removeMultiBodyConstraint(l.constraint.get());
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& b : boxes) world.removeRigidBody(b.body.get());
    if (terrain_body) world.removeRigidBody(terrain_body.get());
  }
};

World::World(const Heightfield& heightfield, const Terrain& terrain, const WorldSettings& settings)
    : impl_(std::make_unique<Impl>()),
      heightfield_(heightfield),
      terrain_(terrain),
      settings_(settings) {
  if (!(settings.time_step > 0.0)) throw std::invalid_argument("world: time step must be > 0");
  FrictionWorld& w = impl_->world;
  w.setGravity(toBt(settings.gravity));
  btContactSolverInfo& info = w.getSolverInfo();
  info.m_numIterations = settings.solver_iterations;
  info.m_erp = settings.erp;
  info.m_erp2 = settings.contact_erp;
  info.m_frictionERP = settings.friction_erp;
  info.m_globalCfm = settings.cfm;
  info.m_restitution = 0.0;
  info.m_splitImpulse = false;
  info.m_leastSquaresResidualThreshold = settings.residual_threshold;
  info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD | SOLVER_USE_2_FRICTION_DIRECTIONS |
                      SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;

  // Spheres (feet) against the terrain through our own grid contacts (one contact per face
  // touched, no internal-edge points, a fraction of Bullet's generic cost).
  impl_->sphere_contacts =
      std::make_unique<SphereHeightfieldRegistration>(impl_->dispatcher, heightfield);
  impl_->terrain_shape = makeBulletHeightfieldShape(heightfield);
  btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, impl_->terrain_shape.get());
  ci.m_startWorldTransform.setIdentity();
  ci.m_startWorldTransform.setOrigin(toBt(bulletHeightfieldOrigin(heightfield)));
  ci.m_friction = 1.0;  // replaced per contact point by the terrain's friction
  ci.m_restitution = 0.0;
  impl_->terrain_body = std::make_unique<btRigidBody>(ci);
  w.addRigidBody(impl_->terrain_body.get());
  w.terrain_object = impl_->terrain_body.get();
  w.terrain = &terrain;
}

World::~World() {
  if (impl_->robot) impl_->robot->removeFromWorld(impl_->world);
}

void World::addRobot(MultiBody& robot) {
  if (impl_->robot) throw std::logic_error("world: has a robot already");
  robot.addToWorld(impl_->world);
  impl_->robot = &robot;
  // Friction anchors on the robot's colliders: a contact point inside its friction cone keeps
  // its place on the ground from step to step, so a standing foot does not creep (friction at
  // the velocity level alone lets tiny errors add up to millimetres per second).
  btMultiBody& body = robot.body();
  auto anchor = [](btCollisionObject* c) {
    if (c) c->setCollisionFlags(c->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  };
  anchor(body.getBaseCollider());
  for (int i = 0; i < body.getNumLinks(); ++i) anchor(body.getLink(i).m_collider);
}

void World::addJointLimit(int joint, double lower, double upper) {
  if (!impl_->robot) throw std::logic_error("world: addJointLimit before addRobot");
  Impl::Limit l;
  l.link = impl_->robot->joints().at(joint).link;
  l.lower = lower;
  l.upper = upper;
  l.constraint = std::make_unique<btMultiBodyJointLimitConstraint>(&impl_->robot->body(), l.link,
                                                                   lower, upper);
  impl_->limits.push_back(std::move(l));
}

void World::addJointFriction(int joint, double friction) {
  if (!impl_->robot) throw std::logic_error("world: addJointFriction before addRobot");
  if (!(friction > 0.0)) return;
  const int link = impl_->robot->joints().at(joint).link;
  auto c = std::make_unique<btMultiBodyJointMotor>(&impl_->robot->body(), link, 0.0,
                                                   friction * settings_.time_step);
  impl_->world.addMultiBodyConstraint(c.get());
  impl_->constraints.push_back(std::move(c));
}

int World::addBox(const Isometry3& w_T_box, const Vector3& half_extents, double mass,
                  double friction) {
  Impl::Box b;
  b.shape = std::make_unique<btBoxShape>(toBt(half_extents));
  btVector3 inertia(0, 0, 0);
  if (mass > 0.0) b.shape->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, b.shape.get(), inertia);
  ci.m_startWorldTransform = toBt(w_T_box);
  ci.m_friction = friction;
  ci.m_restitution = 0.0;
  ci.m_linearDamping = 0.0;
  ci.m_angularDamping = 0.0;
  b.body = std::make_unique<btRigidBody>(ci);
  b.body->setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addRigidBody(b.body.get());
  impl_->boxes.push_back(std::move(b));
  return static_cast<int>(impl_->boxes.size()) - 1;
}

Isometry3 World::boxPose(int box) const {
  return fromBt(impl_->boxes.at(box).body->getWorldTransform());
}

Vector3 World::boxLinearVelocity(int box) const {
  return fromBt(impl_->boxes.at(box).body->getLinearVelocity());
}

const btCollisionObject* World::boxObject(int box) const {
  return impl_->boxes.at(box).body.get();
}

void World::step() {
  if (!impl_->limits.empty()) impl_->updateLimits(settings_.time_step);
  // maxSubSteps = 0: exactly one internal step of time_step, no interpolation, so what was
  // applied before this call acts for this step only.
  impl_->world.stepSimulation(settings_.time_step, 0, settings_.time_step);
  time_ += settings_.time_step;
}

ContactResult World::contactOn(const btCollisionObject* object) const {
  ContactResult r;
  btDispatcher* dispatcher = const_cast<btCollisionDispatcher*>(&impl_->dispatcher);
  double normal_weight = 0.0;
  Vector3 normal_sum = Vector3::Zero();
  Vector3 deepest_normal = Vector3::Zero();
  double deepest = kContactDistance;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool is_0 = manifold->getBody0() == object;
    const bool is_1 = manifold->getBody1() == object;
    if (!is_0 && !is_1) continue;
    // Bullet's normal on B points from B towards A; forces on A are along +normal.
    const double sign = is_0 ? 1.0 : -1.0;
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& pt = manifold->getContactPoint(j);
      const Vector3 n = sign * fromBt(pt.m_normalWorldOnB);
      const Vector3 f = (n * pt.m_appliedImpulse +
                         sign * (fromBt(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                                 fromBt(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2)) /
                        settings_.time_step;
      const bool touching = pt.getDistance() <= kContactDistance || pt.m_appliedImpulse > 0.0;
      if (!touching) continue;
      ++r.points;
      r.force += f;
      normal_sum += pt.m_appliedImpulse * n;
      normal_weight += pt.m_appliedImpulse;
      if (pt.getDistance() <= deepest) {
        deepest = pt.getDistance();
        deepest_normal = n;
      }
    }
  }
  r.contact = r.points > 0;
  if (normal_weight > 0.0 && normal_sum.norm() > 0.0) {
    r.normal = normal_sum.normalized();
  } else if (r.contact) {
    r.normal = deepest_normal;
  }
  return r;
}

void World::bodyBoxes(const Vector3& inside, std::vector<OrientedBox>& out) const {
  out.clear();
  const btCollisionObjectArray& objects = impl_->world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* object = objects[i];
    if (object == impl_->terrain_body.get()) continue;
    const OrientedBox box = enclosingBox(*object);
    if (boxContains(box, inside)) continue;
    out.push_back(box);
  }
}

namespace {

void addBodyShape(const btCollisionShape& shape, const btTransform& w_T_shape,
                  std::vector<BodyShape>& out) {
  BodyShape b;
  b.w_T_shape = fromBt(w_T_shape);
  switch (shape.getShapeType()) {
    case BOX_SHAPE_PROXYTYPE:
      b.type = BodyShape::Type::kBox;
      b.half_extents = fromBt(static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin());
      break;
    case SPHERE_SHAPE_PROXYTYPE:
      b.type = BodyShape::Type::kSphere;
      b.half_extents.setConstant(static_cast<const btSphereShape&>(shape).getRadius());
      break;
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto& cylinder = static_cast<const btCylinderShape&>(shape);
      if (cylinder.getUpAxis() != 2)
        throw std::logic_error("world: only cylinders along z (btCylinderShapeZ) are supported");
      b.type = BodyShape::Type::kCylinder;
      b.half_extents = fromBt(cylinder.getHalfExtentsWithMargin());
      break;
    }
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto& compound = static_cast<const btCompoundShape&>(shape);
      for (int i = 0; i < compound.getNumChildShapes(); ++i)
        addBodyShape(*compound.getChildShape(i), w_T_shape * compound.getChildTransform(i), out);
      return;
    }
    default:
      throw std::logic_error("world: a body shape that is not a box, sphere or cylinder");
  }
  out.push_back(b);
}

}  // namespace

void World::bodyShapes(std::vector<BodyShape>& out) const {
  out.clear();
  const btCollisionObjectArray& objects = impl_->world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* object = objects[i];
    if (object == impl_->terrain_body.get()) continue;
    addBodyShape(*object->getCollisionShape(), object->getWorldTransform(), out);
  }
}

const RayQuery& World::rayQuery() const {
  return *impl_;
}

btMultiBodyDynamicsWorld& World::bulletWorld() {
  return impl_->world;
}

}  // namespace stride::sim
