# Trot over random rough ground (4 cm bumps, 0.4 m wavelength) after a flat start, with a
# lateral push half way and a patch of low friction.
robot:
  urdf: ../robots/anymal_class.urdf
  config: ../robots/anymal_class.yaml
  position: [0.0, 0.0]
terrain:
  center: [2.5, 0.0]
  size: [9.0, 4.0]
  resolution: 0.02
  friction: 0.8
  features:
    - rough: {amplitude: 0.04, wavelength: 0.4, seed: 7}
      region: {x: [0.8, .inf]}
  friction_regions:
    - region: {x: [2.5, 3.0]}
      friction: 0.4
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.3, gait: trot}
  - {t: 13.0, v_x: 0.0, gait: stand}
pushes:
  - {t: 6.0, impulse: 15.0, direction: [0.0, 1.0, 0.0]}
duration: 14.0
seed: 7
goal: {x: [3.0, .inf]}
