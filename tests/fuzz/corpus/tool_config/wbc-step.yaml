torso_linear: {priority: 2, weight: 1, kp: 100, kd: 20}
torso_angular: {priority: 2, weight: 1, kp: 100, kd: 20}
swing_foot: {priority: 2, weight: 1, kp: 400, kd: 40}
contact_force: {priority: 3, weight: 0.001}
friction: {mu: 0.6, facets: 4, inscribed: true, min_normal_force: 5, max_normal_force: 500}
contact: {early_touchdown_phase: 0.9, use_measured_contact: true, late_touchdown_speed: 0.1}
torque_limit_scale: 1.0
joint: {kp: 0, kd: 1}
safe: {hold_previous_ticks: 10, kp: 50, kd: 2}
ho: {regularization: 1e-8, polish_rounds: 1, rank_tolerance: 1e-9}
