// A stand-in controller for simulate's tool tests: reads frames on stdin and passes every one
// on (as the real pipeline's tools do); on each RobotState seq k it first writes a JointCommand
// seq k holding the joint positions of the first RobotState with a PD (the tick protocol).
// Flags make it misbehave on purpose:
//   --wrong-seq K   answer tick K with seq K + 1
//   --close-at K    exit without answering tick K
//   --stall-at K    stop answering at tick K (keeps reading)
//   --kill-at K     die of SIGKILL at tick K (a stage killed mid-run)
//   --stop-at K     stop itself with SIGSTOP at tick K, before answering (a hung stage)
//   --short         send a torque array one joint short
//   --limp          zero gains (the robot falls)
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "stride/io/frame_builder.hpp"
#include "stride/io/reader.hpp"
#include "stride/io/writer.hpp"

int main(int argc, char** argv) {
  long wrong_seq = -1, close_at = -1, stall_at = -1, kill_at = -1, stop_at = -1;
  bool short_torque = false, limp = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--wrong-seq" && i + 1 < argc) wrong_seq = std::atol(argv[++i]);
    if (a == "--close-at" && i + 1 < argc) close_at = std::atol(argv[++i]);
    if (a == "--stall-at" && i + 1 < argc) stall_at = std::atol(argv[++i]);
    if (a == "--kill-at" && i + 1 < argc) kill_at = std::atol(argv[++i]);
    if (a == "--stop-at" && i + 1 < argc) stop_at = std::atol(argv[++i]);
    if (a == "--short") short_torque = true;
    if (a == "--limp") limp = true;
  }
  using namespace stride;
  io::Writer out(1);
  io::ReaderOptions options;
  options.before_read = [&] { out.flush(); };
  io::Reader in(0, options);
  io::Frame frame;
  io::FrameBuilder builder;
  std::vector<double> q_hold;
  while (in.next(frame)) {
    if (const auto* state = frame.payload<fb::RobotState>()) {
      const long k = static_cast<long>(frame.seq());
      if (k == close_at) return 0;
      if (k == kill_at) {
        out.flush();
        ::kill(::getpid(), SIGKILL);
      }
      if (k == stop_at) {
        out.flush();
        ::kill(::getpid(), SIGSTOP);  // continued only by simulate's SIGCONT when it gives up
      }
      if (q_hold.empty())
        q_hold.assign(state->joint_position()->begin(), state->joint_position()->end());
      if (stall_at < 0 || k < stall_at) {
        const std::size_t n = q_hold.size();
        std::vector<double> torque(short_torque ? n - 1 : n, 0.0), velocity(n, 0.0);
        std::vector<double> kp(n, limp ? 0.0 : 300.0), kd(n, limp ? 0.0 : 8.0);
        auto cmd =
            fb::CreateJointCommandDirect(builder.fbb(), &torque, &q_hold, &velocity, &kp, &kd);
        const std::uint64_t seq = k == wrong_seq ? k + 1 : k;
        out.write(builder.finish(cmd, {frame.stamp(), seq, "controller-stub"}));
      }
    }
    out.write(frame);
  }
  out.flush();
  return 0;
}
