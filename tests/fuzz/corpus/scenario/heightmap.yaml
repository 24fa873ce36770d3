# Trot over a terrain read from a 16-bit PNG (examples/terrains/heightmap.png, written by
# examples/terrains/make_heightmap.py): a mound, a 12 cm platform and ripples. The image
# follows grid_map's convention: x up and y left seen from above, centred at `center`.
robot:
  urdf: ../robots/anymal_class.urdf
  config: ../robots/anymal_class.yaml
  position: [0.0, 0.0]
terrain:
  center: [2.5, 0.0]
  size: [7.0, 4.0]
  resolution: 0.02
  friction: 0.8
  features:
    - heightmap:
        file: ../terrains/heightmap.png
        resolution: 0.02
        min_height: 0.0
        max_height: 0.3
        center: [2.5, 0.0]
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.25, gait: trot}
  - {t: 17.0, v_x: 0.0, gait: stand}
duration: 18.0
seed: 1
goal: {x: [4.0, .inf]}
