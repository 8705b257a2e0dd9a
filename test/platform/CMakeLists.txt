concord_add_test(test_ipopt_blas SOURCES test_ipopt_blas.cpp LIBS concord::ipopt ${CMAKE_DL_LIBS})
add_test(NAME test_process_links
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_process_links.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_process_links PROPERTIES LABELS unit TIMEOUT 60)
