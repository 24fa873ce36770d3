# The thesis' trot over a 14 cm step (chapter 6, Fig. 6.1, 6.3, 6.5-6.7): up onto a 1.2 m
# platform at x = 1 m and back down at x = 2.2 m.
robot:
  urdf: ../robots/anymal_class.urdf
  config: ../robots/anymal_class.yaml
  position: [0.0, 0.0]
terrain:
  center: [2.0, 0.0]
  size: [8.0, 4.0]
  resolution: 0.01
  friction: 0.8
  features:
    - step: {x: 1.0, height: 0.14, length: 1.2}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.25, gait: trot}
  - {t: 15.0, v_x: 0.0, gait: stand}
duration: 16.0
seed: 1
goal: {x: [3.0, .inf], y: [-0.5, 0.5]}
