#pragma once
// One SceneSpec built as a Bullet dynamics world with the settings of one preset. Owns every Bullet
// object it makes; destroying it frees them all.

#include <memory>
#include <vector>

#include "bench_types.h"
#include "bullet_settings.h"

class btBroadphaseInterface;
class btCollisionAlgorithmCreateFunc;
class btCollisionDispatcher;
class btConstraintSolver;
class btConvexPenetrationDepthSolver;
class btDefaultCollisionConfiguration;
class btDiscreteDynamicsWorld;
class btMLCPSolverInterface;
class btRigidBody;

namespace bench {

class BulletShape;

class BulletWorld {
public:
  BulletWorld(const SceneSpec& scene, const BulletSettings& settings);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// Exactly one internal Bullet step of `dt`: no accumulator, no interpolation.
  void step(double dt);
  /// The bodies' states in the order of SceneSpec::bodies.
  void readStates(std::vector<BodyState>& out) const;

private:
  void addBody(const BodySpec& spec, const BulletSettings& settings);

  // Declared in the order of construction, so that members are destroyed dependents first.
  std::unique_ptr<btDefaultCollisionConfiguration> collisionConfiguration_;
  std::unique_ptr<btConvexPenetrationDepthSolver> penetrationSolver_;
  std::unique_ptr<btCollisionAlgorithmCreateFunc> singlePointConvex_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMLCPSolverInterface> mlcpAlgorithm_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<BulletShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

}  // namespace bench
