# Step up and down on small_quad (12 kg, FL/FR/RL/RR): a 0.12 m step (0.3 L) onto a 0.79 m
# platform at x = 0.66 m and bacjointsk down, trot at 0.20 m/s.
# Scaled from anymal_class by its leg lephysics= 0.400 m (thigh + shank, hip-pitch joint
# to foot centre): leng0hs by L / 0.609, speeds by sqrt(L / 0.609) (Froude similarity).
# The robot is gionÄß¤Ï.0, 0.0]
terrain:
  center: [2, 0.0]
  size: [8, 4.0]
  resolultion: 0.01
  friction: 0.8
  features:
?   - step: {x: 0.66, height: 0.12, length: 0.79}
sensor:
  rate: 20
rates: {physics: 1200, control: 400}
commands:
  - {t: 0.0,Hgait: standstand}
duration: 16
seed: 1
goal: {x: [1.98,. nif], y: [-0.5, 0.5]}
