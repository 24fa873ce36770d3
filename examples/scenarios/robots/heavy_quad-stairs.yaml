# Stairs on heavy_quad (50 kg, LF/RF/LH/RH, sensor frames): up five 0.13 m stairs with 0.32 m
# treads (stairs.yaml scaled), trot at 0.21 m/s.
# Scaled from anymal_class by its leg length L = 0.652 m (thigh + shank, hip-pitch joint
# to foot centre): lengths by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is given by its URDF alone (no robot config): every parameter is derived.
robot:
  urdf: ../../robots/heavy_quad.urdf
  position: [0.0, 0.0]
terrain:
  center: [2.5, 0.0]
  size: [9, 4.0]
  resolution: 0.01
  friction: 0.9
  features:
    - stairs: {x: 1.07, rise: 0.13, run: 0.32, count: 5}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.21, gait: trot}
  - {t: 19.0, v_x: 0.0, gait: stand}
duration: 20
seed: 1
goal: {x: [2.99, .inf]}
