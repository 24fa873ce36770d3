# The dynamic lateral walk over a step (thesis Fig. 6.4): forward over a 10 cm step, up onto a
# 1.2 m platform at x = 1 m and back down at x = 2.2 m. "Lateral" names the gait's footfall
# sequence (LH, LF, RH, RF: each hind foot followed by the front foot on the same side, the
# lateral-sequence walk of quadrupeds), not the direction of travel; its support alternates
# between three feet and two (a lateral or a diagonal pair).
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
    - step: {x: 1.0, height: 0.10, length: 1.2}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.2, gait: dynamic_lateral_walk}
  - {t: 17.0, v_x: 0.0, gait: stand}
duration: 18.0
seed: 1
goal: {x: [2.8, .inf]}
