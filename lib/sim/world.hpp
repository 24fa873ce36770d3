#pragma once
// The Bullet world: a btMultiBodyDynamicsWorld with the terrain heightfield, optional boxes and
// the robot's btMultiBody (multibody_builder.hpp), stepped one Bullet step per call so that
// the joint torques and forces applied before a step act for exactly that step (Bullet clears
// external forces after every internal substep).
//
// Settings a robotics user tunes rather than Bullet's game defaults (1/60 s, 10 iterations):
// the caller's step (about 1 kHz), 100 solver iterations, the sequential-impulse solver (not
// the MLCP one, which has blown up on heightfields), two friction directions per contact with
// a friction pyramid (SOLVER_DISABLE_IMPLICIT_CONE_FRICTION: Bullet's cone projection has let
// feet slide), warm starting, no restitution, no sleeping.
//
// Friction: Bullet multiplies the two objects' coefficients; the terrain's coefficient is set
// per contact point from Terrain::friction at the point (after collision detection, before the
// solver), so friction regions act where the foot is. Robot colliders should have friction 1.
// Spheres (feet) meet the terrain through sphere_heightfield_contact.hpp, not Bullet's
// per-triangle path.
#include <memory>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/sim/depth_sensor.hpp"

class btCollisionObject;
class btMultiBodyDynamicsWorld;

namespace stride::sim {

class Heightfield;
class MultiBody;
class Terrain;

struct WorldSettings {
  double time_step = 1.0 / 1200.0;  // s, one Bullet step
  int solver_iterations = 100;
  double erp = 0.2;           // joint limits
  double contact_erp = 0.2;   // contacts
  double friction_erp = 0.2;  // friction anchors
  double cfm = 0.0;
  // The solver stops early when an iteration's squared impulse changes sum below this
  // ((N s)^2): warm-started standing contacts converge in a few iterations.
  double residual_threshold = 1e-12;
  Vector3 gravity = Vector3(0.0, 0.0, -kGravity);  // m/s^2, W
};

// What the contact manifolds say about one collision object after a step.
struct ContactResult {
  bool contact = false;              // a manifold point within kContactDistance, or a force
  Vector3 force = Vector3::Zero();   // total contact force on the object, W (N)
  Vector3 normal = Vector3::Zero();  // force-weighted contact normal into the object, unit
  int points = 0;                    // manifold points in contact
};

class World {
 public:
  // A manifold point this close (m) or closer counts as touching even without force.
  static constexpr double kContactDistance = 1e-3;

  // Keeps references: heightfield and terrain must outlive the world.
  World(const Heightfield& heightfield, const Terrain& terrain, const WorldSettings& settings);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Adds the robot (the world keeps a reference; remove happens in the destructor).
  void addRobot(MultiBody& robot);
  // A joint-limit constraint on a joint of the robot (MultiBody joint index); it takes part in
  // the solve only while the joint is near a limit.
  void addJointLimit(int joint, double lower, double upper);
  // Coulomb joint friction (N m or N): a velocity constraint to zero whose impulse is bounded by
  // friction * time_step, Bullet's way of modelling dry friction exactly.
  void addJointFriction(int joint, double friction);

  // A box: static when mass is 0. Returns its index.
  int addBox(const Isometry3& w_T_box, const Vector3& half_extents, double mass,
             double friction = 1.0);
  Isometry3 boxPose(int box) const;
  Vector3 boxLinearVelocity(int box) const;
  const btCollisionObject* boxObject(int box) const;

  // One Bullet step of settings.time_step.
  void step();
  double time() const { return time_; }
  const WorldSettings& settings() const { return settings_; }

  // Contact on an object (a robot link collider, a box) from the last step's manifolds.
  ContactResult contactOn(const btCollisionObject* object) const;

  // Every collision object except the terrain as an enclosing box, in W, skipping those whose
  // box contains `inside` (the camera's own housing). For the depth sensor.
  void bodyBoxes(const Vector3& inside, std::vector<OrientedBox>& out) const;
  // Every collision object except the terrain as its primitives (each child of a link's compound
  // shape, each box) in W, for the depth sensor's exact intersection.
  void bodyShapes(std::vector<BodyShape>& out) const;
  // Bullet's rayTest over every object but the terrain (the depth sensor casts against the
  // heightfield itself), skipping those whose box contains the ray's origin.
  const RayQuery& rayQuery() const;

  btMultiBodyDynamicsWorld& bulletWorld();
  const Heightfield& heightfield() const { return heightfield_; }
  const Terrain& terrain() const { return terrain_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const Heightfield& heightfield_;
  const Terrain& terrain_;
  WorldSettings settings_;
  double time_ = 0.0;
};

}  // namespace stride::sim
