# Test support shared by several test binaries. The allocation counter is an object library:
# linking it puts its object, and so its malloc, into the executable itself, which is what
# interposes the C library's (a static archive's member would only be pulled in on demand).
add_library(stride_test_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(stride_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
