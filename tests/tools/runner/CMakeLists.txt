# tests for tools/runner/: the scenario file, its key bounds and the runner
bifurc_add_test(scenario_test scenario_test.cc bifurc::scenario)
# every numeric key of the registry just past / just inside each bound
bifurc_add_test(key_bounds_test key_bounds_test.cc bifurc::scenario)
bifurc_add_test(runner_test runner_test.cc bifurc::runner)
