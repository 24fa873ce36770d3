# flying trot: a trot whose swings (0.6 of the cycle, duty factor 0.4) overlap, so twice per
# cycle, for 0.1 of it, no foot is on the ground: full flight phases at [0.5, 0.6) and
# [0.0, 0.1) of the cycle. The (RF, LH) swing wraps over the cycle boundary.
name: flying_trot
cycle_time: 0.6
legs:
  - {leg: LF, liftoff: 0.0, touchdown: 0.6}
  - {leg: RF, liftoff: 0.5, touchdown: 0.1}
  - {leg: LH, liftoff: 0.5, touchdown: 0.1}
  - {leg: RH, liftoff: 0.0, touchdown: 0.6}
