# pytest tests of the Python module `bifurc` (tools/python/, docs/python.md), one ctest test per
# file (so that ctest -j runs them side by side). They run build/python's package with
# Debian's /usr/bin/python3 and python3-pytest, and build/bin/bifurc as the reference.
# NAME:COST: the cost (seconds measured on the 2-core machine under load) makes a parallel
# ctest start the slow ones first (tests/test_costs.cmake says why).
foreach(pair run:12 detect:6 stream:12 phantom:3 batch:8 outside:40)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 cost)
  if(BIFURC_PYTHON)
    add_test(NAME python_${name}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300 COST ${cost}
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BIFURC=$<TARGET_FILE:bifurc>;BIFURC_SOURCE_DIR=${CMAKE_SOURCE_DIR};${BIFURC_TEST_CACHE_ENVIRONMENT}")
  else()
    # The sanitizer build (tools/test.sh --asan) does not build the module (CMakeLists.txt,
    # BIFURC_PYTHON): the test states why and is reported as skipped.
    add_test(NAME python_${name} COMMAND sh -c "echo 'skipped: BIFURC_PYTHON is OFF in this build (sanitizer builds): an ASan/UBSan-built extension does not load into the uninstrumented /usr/bin/python3 (ImportError: undefined symbol __ubsan_vptr_type_cache; with -shared-libasan the runtime must be LD_PRELOADed first)'; exit 77")
    set_tests_properties(python_${name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
