horizon: {max_segment_duration: 0.2, min_phase_duration: 0.05, sample_interval: 0.02}
costs:
  acceleration: {x: 1, y: 1, z: 1, yaw: 1, pitch: 1, roll: 1}
  previous: {position: 1, velocity: 0.1}
  initial: {position: 100, velocity: 10}
  final: {position: 10, velocity: 1}
constraints: {zmp_margin: 0.02, min_normal_force: 10, kinematic_soft_samples: 4, kinematic_margin: 0.02}
torso: {filter_time_constant: 0.1, pitch_scale: 1.0}
nominal_height: 0.5
solver: {warm_start: true, max_iterations: 100, tolerance: 1e-6, slsqp_coefficient_space: false, slsqp_max_evaluations: 200}
