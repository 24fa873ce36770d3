stride_add_gtest(NAME stride_test_qp
  SOURCES dense_qp_solver_test.cpp hessian_factor_test.cpp dense_qp_solver_nlopt_test.cpp
  LIBS NLopt::nlopt)

# Its own binary: the allocation counter interposes malloc for the whole process.
stride_add_gtest(NAME stride_test_qp_no_malloc SOURCES dense_qp_solver_malloc_test.cpp
  LIBS stride_test_allocation_counter)
