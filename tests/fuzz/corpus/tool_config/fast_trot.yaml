# fast trot: the trot with a 0.6 s cycle (duty factor 0.5), for speeds around 0.5 m/s. Each
# diagonal pair stands for 0.3 s instead of 0.4 s, so the support line sweeps less far sideways
# under the CoM per stance, and the body's sideways sway (which shows as velocity error) is smaller.
name: fast_trot
cycle_time: 0.6
legs:
  - {leg: LF, liftoff: 0.0, touchdown: 0.5}
  - {leg: RF, liftoff: 0.5, touchdown: 1.0}
  - {leg: LH, liftoff: 0.5, touchdown: 1.0}
  - {leg: RH, liftoff: 0.0, touchdown: 0.5}
