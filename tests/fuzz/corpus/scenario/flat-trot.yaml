# Trot forward on flat ground: the simplest closed loop (simulate(1) documents every key).
robot:
  urdf: ../robots/anymal_class.urdf
  config: ../robots/anymal_class.yaml
  position: [0.0, 0.0]        # x, y (m); z is chosen so the feet rest on the ground
terrain:
  center: [2.0, 0.0]
  size: [8.0, 4.0]
  resolution: 0.02
  friction: 0.8
  features:
    - flat: {height: 0.0}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.3, gait: trot}
  - {t: 9.0, v_x: 0.0, gait: stand}
duration: 10.0
seed: 1
goal: {x: [2.0, .inf]}
