# trot: the diagonal pairs (LF, RH) and (RF, LH) swing in alternation, duty factor 0.5; the
# support is a line between the two stance feet.
name: trot
cycle_time: 0.8
legs:
  - {leg: LF, liftoff: 0.0, touchdown: 0.5}
  - {leg: RF, liftoff: 0.5, touchdown: 1.0}
  - {leg: LH, liftoff: 0.5, touchdown: 1.0}
  - {leg: RH, liftoff: 0.0, touchdown: 0.5}
