# Unit tests of lib/report: analytic records built in memory with io::FrameBuilder.
stride_add_gtest(NAME stride_test_report
  SOURCES record_report_test.cpp support_margin_test.cpp scenario_info_test.cpp
          stage_timing_test.cpp)
