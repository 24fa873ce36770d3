# Step up and down on heavy_quad (50 kg, LF/RF/LH/RH, sensor frames): a 0.20 m step (0.3 L) onto
# a 1.28 m platform at x = 1.07 m and back down, trot at 0.26 m/s.
# Scaled from anymal_class by its leg length L = 0.652 m (thigh + shank, hip-pitch joint
# to foot centre): lengths by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is given by its URDF alone (no robot config): every parameter is derived.
robot:
  urdf: ../../robots/heavy_quad.urdf
  position: [0.0, 0.0]
terrain:
  center: [2, 0.0]
  size: [8, 4.0]
  resolution: 0.01
  friction: 0.8
  features:
    - step: {x: 1.07, height: 0.2, length: 1.28}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.26, gait: trot}
  - {t: 15.0, v_x: 0.0, gait: stand}
duration: 16
seed: 1
goal: {x: [3.21, .inf], y: [-0.5, 0.5]}
