stride_add_gtest(NAME stride_test_common
  SOURCES euler_zyx_test.cpp polynomial_test.cpp sample_statistics_test.cpp yaml_section_test.cpp
  LIBS yaml-cpp)
