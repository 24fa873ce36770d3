#pragma once
// A bare Bullet collision world for the tests: a Heightfield as Bullet's shape (through
// lib/sim's own conversion) plus static boxes, and the RayQuery that answers with Bullet's
// rayTest over all of them, the reference the fast ray caster is checked against.
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "stride/sim/bullet_heightfield.hpp"
#include "stride/sim/depth_sensor.hpp"
#include "stride/sim/heightfield.hpp"

namespace stride::sim::test {

inline btVector3 toBt(const Vector3& v) {
  return btVector3(v.x(), v.y(), v.z());
}

class BulletTestWorld : public RayQuery {
 public:
  explicit BulletTestWorld(const Heightfield& heightfield)
      : dispatcher_(&configuration_),
        world_(&dispatcher_, &broadphase_, &configuration_),
        shape_(makeBulletHeightfieldShape(heightfield)) {
    terrain_.setCollisionShape(shape_.get());
    btTransform t;
    t.setIdentity();
    t.setOrigin(toBt(bulletHeightfieldOrigin(heightfield)));
    terrain_.setWorldTransform(t);
    world_.addCollisionObject(&terrain_);
  }
  ~BulletTestWorld() override {
    for (auto& b : boxes_) world_.removeCollisionObject(b.object.get());
    world_.removeCollisionObject(&terrain_);
  }

  // A static box; returns its enclosing OrientedBox (exactly the box).
  OrientedBox addBox(const Isometry3& w_T_box, const Vector3& half_extents) {
    Box b;
    b.shape = std::make_unique<btBoxShape>(toBt(half_extents));
    b.shape->setMargin(0.0);
    b.object = std::make_unique<btCollisionObject>();
    b.object->setCollisionShape(b.shape.get());
    btTransform t;
    const Eigen::Quaterniond q(w_T_box.linear());
    t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    t.setOrigin(toBt(w_T_box.translation()));
    b.object->setWorldTransform(t);
    world_.addCollisionObject(b.object.get());
    boxes_.push_back(std::move(b));
    world_.updateAabbs();
    return OrientedBox{w_T_box, half_extents};
  }

  // A static box, sphere or cylinder (along z) as Bullet's own shape; returns it.
  BodyShape addShape(const BodyShape& body) {
    Box b;
    if (body.type == BodyShape::Type::kSphere) {
      b.shape = std::make_unique<btSphereShape>(body.half_extents.x());
    } else if (body.type == BodyShape::Type::kCylinder) {
      b.shape = std::make_unique<btCylinderShapeZ>(toBt(body.half_extents));
    } else {
      b.shape = std::make_unique<btBoxShape>(toBt(body.half_extents));
    }
    // Bullet's default margins, as the simulation's robot has (Bullet's convex ray test with
    // a zero margin misses many hits).
    b.object = std::make_unique<btCollisionObject>();
    b.object->setCollisionShape(b.shape.get());
    btTransform t;
    const Eigen::Quaterniond q(body.w_T_shape.linear());
    t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    t.setOrigin(toBt(body.w_T_shape.translation()));
    b.object->setWorldTransform(t);
    world_.addCollisionObject(b.object.get());
    boxes_.push_back(std::move(b));
    world_.updateAabbs();
    return body;
  }
  bool cast(const Vector3& origin, const Vector3& direction, double max_distance,
            double& distance) const override {
    const btVector3 from = toBt(origin), to = toBt(origin + max_distance * direction);
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    cb.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    world_.rayTest(from, to, cb);
    if (!cb.hasHit()) return false;
    distance = cb.m_closestHitFraction * max_distance;
    return true;
  }

  btCollisionWorld& world() { return world_; }

 private:
  struct Box {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btCollisionObject> object;
  };
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  mutable btCollisionWorld world_;
  BulletHeightfieldShape shape_;
  btCollisionObject terrain_;
  std::vector<Box> boxes_;
};

}  // namespace stride::sim::test
