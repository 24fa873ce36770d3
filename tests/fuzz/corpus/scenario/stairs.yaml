# Up a flight of five 12 cm stairs with 30 cm treads, then along the landing.
robot:
  urdf: ../robots/anymal_class.urdf
  config: ../robots/anymal_class.yaml
  position: [0.0, 0.0]
terrain:
  center: [2.5, 0.0]
  size: [9.0, 4.0]
  resolution: 0.01
  friction: 0.9
  features:
    - stairs: {x: 1.0, rise: 0.12, run: 0.30, count: 5}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.2, gait: trot}
  - {t: 19.0, v_x: 0.0, gait: stand}
duration: 20.0
seed: 1
goal: {x: [3.0, .inf]}
