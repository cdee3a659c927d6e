include(GoogleTest)

# bifurc_add_test(NAME SOURCE LIBS...): one GoogleTest executable, tests discovered by ctest.
function(bifurc_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "${BIFURC_TEST_ENVIRONMENT}")
endfunction()
