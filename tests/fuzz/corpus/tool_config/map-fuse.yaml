fusion: {mahalanobis_threshold: 2.5, multi_height_noise: 0.000009, process_noise: 0.0001, min_variance: 0.000001, max_variance: 0.01, bound_sigma: 3}
filter:
  min_range: 0.1
  max_range: 4.0
  crop_box: true
  box_min: [-0.5, -0.3, -0.2]
  box_max: [0.5, 0.3, 0.2]
  voxel_size: 0.01
  outlier_radius: 0.05
  outlier_min_neighbors: 2
self_filter: {padding: 0.02}
