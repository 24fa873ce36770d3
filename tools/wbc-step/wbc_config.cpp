#include "wbc-step/wbc_config.hpp"

#include <cmath>

#include "common/config_file.hpp"

namespace stride::wbcstep {
namespace {

using tool::YamlSection;

void readTask(YamlSection& root, const std::string& key, wbc::TaskPriority& task, Vector3* kp,
              Vector3* kd) {
  YamlSection s = root.section(key);
  s.read("priority", task.priority);
  s.read("weight", task.weight);
  if (!(task.priority >= 2 && task.priority <= 9)) s.fail("priority", "must be in 2..9");
  if (!(task.weight > 0.0) || !std::isfinite(task.weight)) s.fail("weight", "must be > 0");
  if (kp != nullptr) {
    s.read("kp", *kp);
    s.read("kd", *kd);
    if (!(kp->minCoeff() >= 0.0) || !kp->allFinite()) s.fail("kp", "must be finite and >= 0");
    if (!(kd->minCoeff() >= 0.0) || !kd->allFinite()) s.fail("kd", "must be finite and >= 0");
  }
  s.finish();
}

bool finiteAtLeast(double v, double min) {
  return std::isfinite(v) && v >= min;
}

}  // namespace

void readConfig(const std::string& path, wbc::WbcConfig& c, bool& mu_given) {
  YamlSection root = tool::loadConfig(path);
  readTask(root, "torso_linear", c.torso_linear, &c.torso_linear_kp, &c.torso_linear_kd);
  readTask(root, "torso_angular", c.torso_angular, &c.torso_angular_kp, &c.torso_angular_kd);
  readTask(root, "swing_foot", c.swing_foot, &c.swing_kp, &c.swing_kd);
  readTask(root, "contact_force", c.contact_force, nullptr, nullptr);
  {
    YamlSection s = root.section("friction");
    const double mu_before = c.friction.mu;
    c.friction.mu = std::nan("");  // tells whether the file gives mu
    s.read("mu", c.friction.mu);
    mu_given = !std::isnan(c.friction.mu);
    if (!mu_given) c.friction.mu = mu_before;
    s.read("facets", c.friction.facets);
    s.read("inscribed", c.friction.inscribed);
    s.read("min_normal_force", c.friction.min_normal_force);
    s.read("max_normal_force", c.friction.max_normal_force);
    if (!(c.friction.mu > 0.0) || !std::isfinite(c.friction.mu)) s.fail("mu", "must be > 0");
    if (c.friction.facets < 3 || c.friction.facets > 64) s.fail("facets", "must be in 3..64");
    if (!finiteAtLeast(c.friction.min_normal_force, 0.0))
      s.fail("min_normal_force", "must be >= 0");
    if (!std::isfinite(c.friction.max_normal_force) ||
        (c.friction.max_normal_force > 0.0 &&
         c.friction.max_normal_force < c.friction.min_normal_force))
      s.fail("max_normal_force", "must be 0 (none) or >= min_normal_force");
    s.finish();
  }
  {
    YamlSection s = root.section("contact");
    s.read("early_touchdown_phase", c.contact.early_touchdown_phase);
    s.read("use_measured_contact", c.contact.use_measured_contact);
    s.read("late_touchdown_speed", c.late_touchdown_speed);
    if (!(c.contact.early_touchdown_phase >= 0.0 && c.contact.early_touchdown_phase <= 1.0))
      s.fail("early_touchdown_phase", "must be in [0, 1]");
    if (!finiteAtLeast(c.late_touchdown_speed, 0.0)) s.fail("late_touchdown_speed", "must be >= 0");
    s.finish();
  }
  root.read("torque_limit_scale", c.torque_limit_scale);
  if (!(c.torque_limit_scale > 0.0) || !std::isfinite(c.torque_limit_scale))
    root.fail("torque_limit_scale", "must be > 0");
  {
    YamlSection s = root.section("joint");
    s.read("kp", c.joint_kp);
    s.read("kd", c.joint_kd);
    if (!finiteAtLeast(c.joint_kp, 0.0)) s.fail("kp", "must be >= 0");
    if (!finiteAtLeast(c.joint_kd, 0.0)) s.fail("kd", "must be >= 0");
    s.finish();
  }
  {
    YamlSection s = root.section("safe");
    s.read("hold_previous_ticks", c.hold_previous_ticks);
    s.read("kp", c.safe_kp);
    s.read("kd", c.safe_kd);
    if (c.hold_previous_ticks < 0) s.fail("hold_previous_ticks", "must be >= 0");
    if (!finiteAtLeast(c.safe_kp, 0.0)) s.fail("kp", "must be >= 0");
    if (!finiteAtLeast(c.safe_kd, 0.0)) s.fail("kd", "must be >= 0");
    s.finish();
  }
  {
    YamlSection s = root.section("ho");
    s.read("regularization", c.ho.regularization);
    s.read("polish_rounds", c.ho.polish_rounds);
    s.read("rank_tolerance", c.ho.rank_tolerance);
    if (!(c.ho.regularization > 0.0) || !std::isfinite(c.ho.regularization))
      s.fail("regularization", "must be > 0");
    if (c.ho.polish_rounds < 0) s.fail("polish_rounds", "must be >= 0");
    if (!(c.ho.rank_tolerance > 0.0 && c.ho.rank_tolerance < 1.0))
      s.fail("rank_tolerance", "must be in (0, 1)");
    s.finish();
  }
  root.finish();
}

}  // namespace stride::wbcstep
