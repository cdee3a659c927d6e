# tests for tools/studies/: suites, sweep specs and sweeps
bifurc_add_test(suite_test suite_test.cc bifurc::studies)
bifurc_add_test(sweep_spec_test sweep_spec_test.cc bifurc::studies)
bifurc_add_test(sweep_test sweep_test.cc bifurc::pipeline)
bifurc_add_test(comparison_test comparison_test.cc bifurc::studies)
