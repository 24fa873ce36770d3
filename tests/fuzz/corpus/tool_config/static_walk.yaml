# static walk (crawl): one leg at a time in the order LH, LF, RH, RF, each swinging a fifth of
# the cycle (duty factor 0.8) with four-leg support between swings, so the CoM can move into
# the next support triangle. Never fewer than three feet on the ground.
name: static_walk
cycle_time: 2.4
legs:
  - {leg: LF, liftoff: 0.25, touchdown: 0.45}
  - {leg: RF, liftoff: 0.75, touchdown: 0.95}
  - {leg: LH, liftoff: 0.00, touchdown: 0.20}
  - {leg: RH, liftoff: 0.50, touchdown: 0.70}
