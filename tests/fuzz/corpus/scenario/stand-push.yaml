# Standing on flat ground with wbc-step alone (issue 8): no plan, no schedule, no sensor; a
# 10 N s lateral push on the base at 4 s (tests/tools/wbc_step_test.cpp).
robot:
  urdf: ../../../examples/robots/anymal_class.urdf
  config: ../../../examples/robots/anymal_class.yaml
  position: [0.0, 0.0]
terrain:
  center: [0.0, 0.0]
  size: [3.0, 3.0]
  resolution: 0.02
  friction: 0.8
  features:
    - flat: {height: 0.0}
sensor:
  enabled: false
rates: {physics: 1200, control: 400}
pushes:
  - {t: 4.0, impulse: 10.0, direction: [0.0, 1.0, 0.0]}
duration: 10.0
seed: 1
