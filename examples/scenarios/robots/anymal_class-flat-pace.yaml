# Pace on anymal_class (ANYmal-class, 30 kg, LF/RF/LH/RH): the pace gait
# (examples/gaits/pace.yaml) at 0.30 m/s, the Froude equivalent of 0.3 m/s.
# Scaled from anymal_class by its leg length L = 0.609 m (thigh + shank, hip-pitch joint
# to foot centre): lengths by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is given by its URDF alone (no robot config): every parameter is derived.
robot:
  urdf: ../../robots/anymal_class.urdf
  position: [0.0, 0.0]
terrain:
  center: [2, 0.0]
  size: [8, 4.0]
  resolution: 0.02
  friction: 0.8
  features:
    - flat: {height: 0.0}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0, gait: stand}
  - {t: 1.0, v_x: 0.3, gait: pace}
  - {t: 9.0, v_x: 0.0, gait: stand}
duration: 10
seed: 1
goal: {x: [1.68, .inf]}
