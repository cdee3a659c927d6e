# Fuzz targets (tests/fuzz/README.md), one per parser the project owns, each with a seed corpus
# in corpus/<target>/. With BIFURC_FUZZ (the clang sanitizer build, build-asan/; tools/scripts/fuzz.sh)
# they are libFuzzer binaries in fuzz/; otherwise corpus_main.cc runs each corpus once. Either
# way every corpus is a ctest case (fuzz_corpus.<target>): the inputs that once crashed stay
# fixed.
add_custom_target(bifurc_fuzzers)

function(bifurc_add_fuzzer name source)
  set(target fuzz_${name})
  if(BIFURC_FUZZ)
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(runs -runs=0)
  else()
    add_executable(${target} ${source} corpus_main.cc)
    set(runs "")
  endif()
  target_link_libraries(${target} PRIVATE ${ARGN})
  target_compile_definitions(${target} PRIVATE BIFURC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(bifurc_fuzzers ${target})
  # A target may share another's seed corpus (scenario_parse: scenario's).
  set(corpus ${name})
  if(DEFINED corpus_of_${name})
    set(corpus ${corpus_of_${name}})
  endif()
  add_test(NAME fuzz_corpus.${name} COMMAND ${target} ${runs} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_corpus.${name} PROPERTIES ENVIRONMENT "${BIFURC_TEST_ENVIRONMENT}")
endfunction()

bifurc_add_fuzzer(sweep_yaml sweep_yaml_fuzz.cc bifurc::pipeline)
bifurc_add_fuzzer(frames_csv frames_csv_fuzz.cc bifurc::pipeline)
bifurc_add_fuzzer(truth truth_fuzz.cc bifurc::pipeline)
bifurc_add_fuzzer(scenario scenario_fuzz.cc bifurc::runner)
set(corpus_of_scenario_parse scenario)
bifurc_add_fuzzer(scenario_parse scenario_parse_fuzz.cc bifurc::scenario)
bifurc_add_fuzzer(suite suite_fuzz.cc bifurc::studies)
bifurc_add_fuzzer(baseline baseline_fuzz.cc bifurc::studies)
bifurc_add_fuzzer(sweep_spec sweep_spec_fuzz.cc bifurc::studies)
bifurc_add_fuzzer(cli cli_fuzz.cc bifurc::cli)
bifurc_add_fuzzer(plus_sequence plus_sequence_fuzz.cc bifurc::formats)
bifurc_add_fuzzer(seq_nrrd seq_nrrd_fuzz.cc bifurc::formats)
