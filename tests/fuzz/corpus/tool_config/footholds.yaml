horizon: 1.0
footholds:
  feedforward_scale: 0.5
  feedback_gain: 0.1
  predict_hip: true
  edge_weight: 1.0
  edge_sigma: 0.02
  critical_distance: 0.05
  safety_margin: 0.02
  step_over_search: 0.3
  unknown_is_unsafe: true
  min_edge_width: 0.1
  reach_radius: 0.2
  default_stance: nominal
  weights: {corrected_x: 1, corrected_y: 1, previous_x: 0.1, previous_y: 0.1}
  default_offset:
    LF: {x: 0.0, y: 0.05}
swing: {apex_height: 0.1, max_apex_height: 0.2, clearance: 0.03, normal_offset: 0.02, normal_fraction: 0.3, max_samples: 20}
