# Step up and down on small_quad (12 kg, FL/FR/RL/RR): a 0.12 m step (0.3 L) onto a 0.79 m
# platform at x = 0.66 m and back down, trot at 0.20 m/s.
# Scaled from anymal_class by its leg length L = 0.400 m (thigh + shank, hip-pitch joint
# to foot centre): lengths by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is given by its URDF alone (no robot config): every parameter is derived.
robot:
  urdf: ../../robots/small_quad.urdf
  position: [0.0, 0.0]
terrain:
  center: [2, 0.0]
  size: [8, 4.0]
  resolution: 0.01
  friction: 0.8
  features:
    - step: {x: 0.66, height: 0.12, length: 0.79}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.2, gait: trot}
  - {t: 15.0, v_x: 0.0, gait: stand}
duration: 16
seed: 1
goal: {x: [1.98, .inf], y: [-0.5, 0.5]}
