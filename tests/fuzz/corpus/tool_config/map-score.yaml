submap_length_x: 2.0
submap_length_y: 2.0
normal_radius: 0.05
inpaint: {method: telea, radius: 0.05, max_distance: 0.5, fill_open_holes: true}
score:
  slope_weight: 1.0
  slope_critical: 0.6
  curvature_weight: 0.5
  curvature_critical: 0.2
  roughness_weight: 0.5
  roughness_critical: 0.05
  uncertainty_weight: 0.2
  uncertainty_critical: 0.1
  unknown_uncertainty: 1.0
  threshold: 0.5
