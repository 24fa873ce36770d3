# pace: the lateral pairs (LF, LH) and (RF, RH) swing in alternation, duty factor 0.5.
name: pace
cycle_time: 0.8
legs:
  - {leg: LF, liftoff: 0.0, touchdown: 0.5}
  - {leg: RF, liftoff: 0.5, touchdown: 1.0}
  - {leg: LH, liftoff: 0.0, touchdown: 0.5}
  - {leg: RH, liftoff: 0.5, touchdown: 1.0}
