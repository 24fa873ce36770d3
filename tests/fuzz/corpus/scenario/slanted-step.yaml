# A static walk over a slanted step (thesis Fig. 6.2): a 10 cm step whose edge is turned by
# 20 degrees, so the left and right feet meet it at different distances.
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
    - slanted_step: {x: 1.0, angle: 0.349, height: 0.10}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.1, gait: static_walk}
  - {t: 23.0, v_x: 0.0, gait: stand}
duration: 24.0
seed: 1
goal: {x: [1.8, .inf]}
