# stand: every foot stays on the ground (duty factor 1). The cycle time only sets how often a
# requested gait switch can happen (switches wait for a cycle boundary).
name: stand
cycle_time: 0.5
legs:
  - {leg: LF}
  - {leg: RF}
  - {leg: LH}
  - {leg: RH}
