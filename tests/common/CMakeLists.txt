stride_add_gtest(NAME stride_test_common SOURCES yaml_section_test.cpp LIBS yaml-cpp)
