# Stairs on anymal_class (ANYmal-class, 30 kg, LF/RF/LH/RH): up five 0.12 m stairs with 0.30 m
# treads (stairs.yaml scaled), trot at 0.20 m/s.
# Scaled from anymal_class by its leg length L = 0.609 m (thigh + shank, hip-pitch joint
# to foot centre): lengths by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is given by its URDF alone (no robot config): every parameter is derived.
robot:
  urdf: ../../robots/anymal_class.urdf
  position: [0.0, 0.0]
terrain:
  center: [2.5, 0.0]
  size: [9, 4.0]
  resolution: 0.01
  friction: 0.9
  features:
    - stairs: {x: 1, rise: 0.12, run: 0.3, count: 5}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.2, gait: trot}
  - {t: 19.0, v_x: 0.0, gait: stand}
duration: 20
seed: 1
goal: {x: [2.8, .inf]}
