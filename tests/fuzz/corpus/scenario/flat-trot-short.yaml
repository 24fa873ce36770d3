# tests/loop: a short flat trot for CI (examples/scenarios/flat-trot.yaml, 4 s, no camera).
robot:
  urdf: ../../examples/robots/anymal_class.urdf
  config: ../../examples/robots/anymal_class.yaml
  position: [0.0, 0.0]
terrain:
  center: [1.5, 0.0]
  size: [5.0, 3.0]
  resolution: 0.02
  friction: 0.8
  features:
    - flat: {height: 0.0}
sensor:
  enabled: false
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 0.5, v_x: 0.3, gait: trot}
duration: 4.0
seed: 1
goal: {x: [0.6, .inf], y: [-0.2, 0.2]}
