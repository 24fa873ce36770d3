# Trot forward on flat ground at 0.5 m/s (issue 9: vel_rms <= 0.1 m/s); flat-trot.yaml at 0.3 m/s.
# With the 0.6 s fast_trot: the 0.8 s trot's longer stances let the diagonal support line sweep
# further sideways under the CoM, and the sway alone gives vel_rms 0.103 m/s at this speed.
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
  - {t: 1.0, v_x: 0.5, gait: fast_trot}
  - {t: 9.0, v_x: 0.0, gait: stand}
duration: 10.0
seed: 1
goal: {x: [3.5, .inf]}
