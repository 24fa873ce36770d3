# The controller's tests run on the example robot through lib/robot; without it only the
# algorithm tests are built.
set(wbc_tests null_space_basis_test.cpp friction_pyramid_test.cpp terrain_normal_test.cpp
              hierarchical_optimization_test.cpp torso_reference_test.cpp config_keys_test.cpp)
if("robot" IN_LIST STRIDE_MODULES)
  list(APPEND wbc_tests whole_body_controller_test.cpp)
endif()
stride_add_gtest(NAME stride_test_wbc SOURCES ${wbc_tests})

# Its own binary: the allocation counter interposes malloc for the whole process.
if("robot" IN_LIST STRIDE_MODULES)
  stride_add_gtest(NAME stride_test_wbc_no_malloc SOURCES no_malloc_test.cpp
    LIBS stride_test_allocation_counter)
endif()
