# The tick protocol's floor: pipe_ring relays one frame around a ring of processes over pipes
# (plain C), for protocol_cost.sh to compare stride's tools with. real_time_factor.sh times the
# whole loop, sweep_throughput.sh the runs per hour of a sweep. Scripts, never tests: speed
# targets are reported, not asserted.
add_executable(pipe_ring pipe_ring.c)
