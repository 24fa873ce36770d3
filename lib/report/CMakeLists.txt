# lib/report: evaluation of a recorded run (README.md): falls, success, velocity tracking, ZMP
# and CoP margins, hip-to-foot distances, foot slip and per-stage compute times. The ZMP is
# lib/motion's (zmpPosition, angularMomentumRate, fitPlane): the report needs the motion module.
target_sources(stride PRIVATE
  record_report.cpp
  scenario_info.cpp
  stage_timing.cpp
  support_margin.cpp)
