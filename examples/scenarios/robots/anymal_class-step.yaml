# Step up and down on anymal_class (ANYmal-class, 30 kg, LF/RF/LH/RH): a 0.18 m step (0.3 L) onto
# a 1.20 m platform at x = 1.00 m and back down, trot at 0.25 m/s.
# Scaled from anymal_class by its leg length L = 0.609 m (thigh + shank, hip-pitch joint
# to foot centre): lengths by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is given by its URDF alone (no robot config): every parameter is derived.
robot:
  urdf: ../../robots/anymal_class.urdf
  position: [0.0, 0.0]
terrain:
  center: [2, 0.0]
  size: [8, 4.0]
  resolution: 0.01
  friction: 0.8
  features:
    - step: {x: 1, height: 0.18, length: 1.2}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.25, gait: trot}
  - {t: 15.0, v_x: 0.0, gait: stand}
duration: 16
seed: 1
goal: {x: [3, .inf], y: [-0.5, 0.5]}
