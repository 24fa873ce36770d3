// Proves that the per-tick calls of lib/robot (kinematics, Jacobians, J̇u, CRBA, RNEA, forward
// dynamics, leg IK, stance torques) allocate nothing once their workspaces exist: every heap
// allocation of the process is counted while they run (tests/support/allocation_counter.hpp),
// in libstride as it is built.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "stride/robot/crba.hpp"
#include "stride/robot/forward_dynamics.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/leg_inverse_kinematics.hpp"
#include "stride/robot/rnea.hpp"
#include "stride/robot/stance_torques.hpp"
#include "test_robots.hpp"

namespace stride::robot {
namespace {

using testing::exampleRobots;
using testing::randomState;

using stride::test::allocationCountingAvailable;
using stride::test::CountAllocations;

TEST(RobotNoMalloc, CounterSeesAllocationsInsideTheLibrary) {
  // The count must be able to fail: sizing a workspace (in libstride) allocates.
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  const auto robots = exampleRobots();
  const RobotModel model =
      loadRobotModel(robots[0].description.urdf_text, robots[0].description.config_text);
  CountAllocations count;
  const DynamicsWorkspace dyn(model);
  EXPECT_GT(count.stop(), 0);
}

TEST(RobotNoMalloc, PerTickCallsAllocateNothing) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  for (const auto& robot : exampleRobots()) {
    SCOPED_TRACE(robot.name);
    const RobotModel model =
        loadRobotModel(robot.description.urdf_text, robot.description.config_text);
    KinematicsWorkspace kin(model);
    DynamicsWorkspace dyn(model);
    LegIkWorkspace ik(model);
    StanceTorquesWorkspace stance(model);
    std::mt19937 rng(71);
    const auto state = randomState(model, rng);
    const VectorX q_nominal = nominalConfiguration(model);
    VectorX q_next(model.nq());
    VectorX q_leg = model.nominalJointPositions().head(model.leg(0).joints.size());
    const std::vector<int> stance_legs{0, 1, 2, 3};
    // A first pass before counting, as a controller's start-up would do.
    computeForwardKinematics(model, kin, q_nominal);
    computeFootJacobians(model, kin);
    computeGravityTerms(model, kin, dyn);
    computeStanceTorques(model, kin, dyn, stance, stance_legs);
    computeLegInverseKinematics(model, ik, 0, getFootPositionBase(model, kin, 0), q_leg);
    bool finite = true;
    CountAllocations count;
    for (int rep = 0; rep < 3; ++rep) {
      computeForwardKinematics(model, kin, state.q);
      updateBodyVelocities(model, kin, state.u);
      computeFootJacobians(model, kin);
      updateFootJdotU(model, kin);
      Vector3 sum = getCenterOfMassWorld(model, kin);
      for (int l = 0; l < model.numLegs(); ++l) {
        sum += getFootPositionWorld(model, kin, l) + getHipPositionWorld(model, kin, l) +
               getFootVelocityWorld(model, kin, l) + getFootJdotU(kin, l);
      }
      finite = finite && sum.allFinite();
      computeMassMatrix(model, kin, dyn);
      computeNonlinearEffects(model, kin, dyn, state.u);
      computeGravityTerms(model, kin, dyn);
      computeInverseDynamics(model, kin, dyn, state.u, dyn.h);
      computeForwardDynamics(model, kin, dyn, state.u, state.tau);
      integrateConfiguration(model, state.q, state.u, 1e-3, q_next);

      computeForwardKinematics(model, kin, q_nominal);
      computeFootJacobians(model, kin);
      computeGravityTerms(model, kin, dyn);
      computeStanceTorques(model, kin, dyn, stance, stance_legs);
      const Position3 target = getFootPositionBase(model, kin, 0) + Vector3(0.02, 0.01, 0.03);
      computeLegInverseKinematics(model, ik, 0, target, q_leg);
    }
    EXPECT_EQ(count.stop(), 0);
    EXPECT_TRUE(finite);
  }
}

}  // namespace
}  // namespace stride::robot
