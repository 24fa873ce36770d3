#include "stride/robot/detail/urdf_document.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <exception>

namespace stride::robot::detail {
namespace {

class MessageCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    add(text);
  }
  void add(const std::string& text) {
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace

UrdfDocument parseUrdfDocument(std::string_view urdf_text) {
  MessageCollector collector;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&collector);
  UrdfDocument document;
  try {
    document.model = urdf::parseURDF(std::string(urdf_text));
  } catch (const std::exception& e) {
    collector.add(e.what());
  }
  console_bridge::useOutputHandler(previous);
  document.messages = collector.text();
  return document;
}

Isometry3 toIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(w, x, y, z).normalized().toRotationMatrix();
  T.translation() = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

}  // namespace stride::robot::detail
