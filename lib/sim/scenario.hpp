#pragma once
// A simulation scenario, parsed strictly from YAML: the robot and its initial pose, the terrain,
// the depth sensor, the rates, the velocity-command schedule, pushes, duration, seed, goal and
// fall limits, physics settings and the --hold gains. Every key is documented in simulate(1);
// an unknown key, a value of the wrong type or out of range fails with a ScenarioError naming
// the key's path (e.g. "terrain.features[1].step.height"), exit status 64; a file the scenario
// names that can't be read fails with exit status 66.
//
// The parser does no I/O: files (the URDF, the robot config, heightmap images) are read through
// the FileReader the caller gives, with paths relative to the scenario's own folder.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/sim/depth_sensor.hpp"
#include "stride/sim/terrain.hpp"

namespace stride::sim {

class ScenarioError : public std::runtime_error {
 public:
  static constexpr int kUsage = 64;      // bad content
  static constexpr int kDataError = 65;  // a named file is malformed (a URDF the model rejects)
  static constexpr int kNoInput = 66;    // a named file can't be read

  ScenarioError(std::string key, const std::string& message, int exit_code = kUsage)
      : std::runtime_error(key.empty() ? message : key + ": " + message),
        key_(std::move(key)),
        exit_code_(exit_code) {}
  const std::string& key() const { return key_; }
  int exitCode() const { return exit_code_; }

 private:
  std::string key_;
  int exit_code_;
};

// Reads a whole file (binary-safe); throws any std::exception when it can't.
using FileReader = std::function<std::string(const std::string& path)>;

struct ScenarioRobot {
  std::string urdf_path;  // as resolved (relative to the scenario's folder)
  std::string urdf_text;
  std::string config_path;  // empty: no robot config
  std::string config_text;
  Position3 position = Position3::Zero();  // base origin in W at t = 0, m
  bool auto_height = true;  // position.z chosen so the lowest foot rests on the terrain
  Quaternion orientation = Quaternion::Identity();  // base orientation in W at t = 0
  std::map<std::string, double> joints;  // initial joint positions by name (others: nominal)
};

struct ScenarioTerrain {
  Terrain terrain;
  Position center = Position(2.0, 0.0);  // centre of the simulated heightfield, m
  Position size = Position(8.0, 4.0);    // its extent along x and y, m
  double resolution = 0.02;              // node spacing, m
};

struct ScenarioSensor {
  bool enabled = true;
  DepthSensorConfig config;  // config.link empty: the robot's camera optical frame
  bool has_offset = false;   // sensor.offset given (without a link and a camera link: on the base)
};

struct VelocityCommandEntry {
  double time = 0.0;     // s, from when this command holds
  double v_x = 0.0;      // m/s, heading frame
  double v_y = 0.0;      // m/s
  double omega_z = 0.0;  // rad/s
  std::string gait;      // empty: keep the current gait
};

struct Push {
  double time = 0.0;                  // s
  Vector3 impulse = Vector3::Zero();  // N s, in W (magnitude times unit direction)
  std::string link;                   // URDF link pushed (empty: the base)
};

struct Goal {
  bool enabled = false;
  Region region;  // the base's x, y must be inside at the end of the run
};

// Absent values are the robot's (lib/robot's RobotParameters fall_min_height, fall_max_tilt),
// filled in when the Simulation loads the robot.
struct FallLimits {
  std::optional<double> min_height;  // m, base origin above the terrain under it
  std::optional<double> max_tilt;    // rad, angle between the base z axis and W's z axis
};

struct PhysicsSettings {
  int solver_iterations = 100;
  double erp = 0.2;                      // joint-limit error reduction per step
  double contact_erp = 0.2;              // contact error reduction per step
  double friction_erp = 0.2;             // friction anchor error reduction
  double cfm = 0.0;                      // constraint force mixing (0: rigid)
  std::optional<double> joint_damping;   // N m s/rad, every joint (else URDF <dynamics>)
  std::optional<double> joint_friction;  // N m, Coulomb, every joint (else URDF <dynamics>)
};

// The --hold PD. Absent values are these defaults scaled to the robot (lib/robot's
// joint_gain_scale j and task_frequency_scale s: kp x j, kd x j / s), filled in when the
// Simulation loads the robot: the ANYmal-class robot's 300 and 8 made an 8 kg robot's light
// shanks oscillate (kd dt / I > 2 at 1200 Hz).
inline constexpr double kDefaultHoldKp = 300.0;  // N m/rad, ANYmal-class robot
inline constexpr double kDefaultHoldKd = 8.0;    // N m s/rad
struct HoldGains {
  std::optional<double> kp;  // N m/rad
  std::optional<double> kd;  // N m s/rad
};

// Longest simulated run (duration and --duration): an hour of simulated time is already
// about an hour of wall time with the whole controller; beyond it a typo (1e300) would run
// until killed.
inline constexpr double kMaxDuration = 3600.0;  // s

struct Scenario {
  std::string name;  // the scenario file's name, for messages
  ScenarioRobot robot;
  ScenarioTerrain terrain;
  ScenarioSensor sensor;
  double physics_rate = 1200.0;                // Hz, a whole multiple of control_rate
  double control_rate = 400.0;                 // Hz
  std::vector<VelocityCommandEntry> commands;  // sorted by time
  std::vector<Push> pushes;                    // sorted by time
  double duration = 10.0;                      // s
  std::uint64_t seed = 0;
  Goal goal;
  FallLimits fall;
  PhysicsSettings physics;
  HoldGains hold;

  int physicsStepsPerTick() const;
};

// Parses scenario YAML. base_dir resolves the relative paths the scenario names; read reads
// them. With load_robot false the robot files are not read (the caller overrides them).
Scenario parseScenario(const std::string& yaml_text, const std::string& name,
                       const std::string& base_dir, const FileReader& read, bool load_robot = true);

}  // namespace stride::sim
