// footholds on a stream simulate made (simulate --hold on the flat-trot scenario, recorded):
// every RobotState of the recording gets exactly one ContactSchedule, Footholds and
// SwingTrajectories right before it, with its stamp and seq; the scenario's first command
// (stand, read before the first tick) runs from the start, so no foot swings; the held robot's
// optimized footholds stay within 1 cm of its feet (invariant of a standing robot); and every
// frame of the recording is passed on unchanged, in order.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "../io/stream_buffers.hpp"
#include "run_process.hpp"

namespace stride {
namespace {

TEST(FootholdsPipeline, OnASimulateRecordingEveryTickGetsItsFrames) {
  const std::string source = STRIDE_SOURCE_DIR;
  const std::string record = ::testing::TempDir() + "/footholds_hold.strd";
  const test::ProcessResult sim = test::runProcess(
      {SIMULATE_BINARY, "--scenario", source + "/examples/scenarios/flat-trot.yaml", "--hold",
       "--duration", "0.1", "--record", record});
  ASSERT_TRUE(std::filesystem::exists(record)) << sim.err;
  const test::ProcessResult r =
      test::runProcess({FOOTHOLDS_BINARY, "--gait-dir", source + "/examples/gaits", record});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<io::Frame> in = test::decode(test::runProcess({"/bin/cat", record}).out);
  const std::vector<io::Frame> out = test::decode(r.out);
  std::size_t states = 0, j = 0;
  for (const io::Frame& f : in) {
    if (f.type() == fb::Payload::RobotState) {
      ++states;
      const std::vector<fb::Payload> order = {fb::Payload::ContactSchedule, fb::Payload::Footholds,
                                              fb::Payload::SwingTrajectories};
      for (fb::Payload type : order) {
        ASSERT_LT(j, out.size());
        ASSERT_EQ(out[j].type(), type) << "seq " << f.seq();
        EXPECT_EQ(out[j].seq(), f.seq());
        EXPECT_EQ(out[j].stamp(), f.stamp());
        if (type == fb::Payload::ContactSchedule) {
          EXPECT_EQ(out[j].payload<fb::ContactSchedule>()->gait()->str(), "stand");
        }
        if (type == fb::Payload::SwingTrajectories) {
          EXPECT_EQ(out[j].payload<fb::SwingTrajectories>()->legs()->size(), 0u);
        }
        if (type == fb::Payload::Footholds) {
          const auto* feet = f.payload<fb::RobotState>()->feet();
          const auto* legs = out[j].payload<fb::Footholds>()->legs();
          ASSERT_EQ(legs->size(), feet->size());
          for (unsigned i = 0; i < legs->size(); ++i) {
            const fb::Vec3* p = legs->Get(i)->optimized();
            const fb::Vec3* q = feet->Get(i)->position();
            EXPECT_LT(std::hypot(p->x() - q->x(), p->y() - q->y()), 0.01) << "leg " << i;
          }
        }
        ++j;
      }
    }
    ASSERT_LT(j, out.size());
    EXPECT_EQ(test::bytesOf(out[j]), test::bytesOf(f));  // passed on unchanged
    ++j;
  }
  EXPECT_EQ(j, out.size());
  EXPECT_GE(states, 40u);
  std::filesystem::remove(record);
}

}  // namespace
}  // namespace stride
