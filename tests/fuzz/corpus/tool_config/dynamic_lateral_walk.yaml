# dynamic lateral walk: the lateral sequence LH, LF, RH, RF a quarter cycle apart, duty factor
# 0.6; support alternates between three feet and two (a lateral or a diagonal pair).
name: dynamic_lateral_walk
cycle_time: 1.2
legs:
  - {leg: LF, liftoff: 0.25, touchdown: 0.65}
  - {leg: RF, liftoff: 0.75, touchdown: 0.15}
  - {leg: LH, liftoff: 0.00, touchdown: 0.40}
  - {leg: RH, liftoff: 0.50, touchdown: 0.90}
