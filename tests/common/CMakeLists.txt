stride_add_gtest(NAME stride_test_common SOURCES sample_statistics_test.cpp yaml_section_test.cpp
  LIBS yaml-cpp)
