concord_add_test(test_ipopt_blas SOURCES test_ipopt_blas.cpp LIBS concord::ipopt ${CMAKE_DL_LIBS})
