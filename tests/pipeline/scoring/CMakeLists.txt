# tests for pipeline/scoring/ (truth files and scores)
bifurc_add_test(scoring_test scoring_test.cc bifurc::pipeline)
bifurc_add_test(metrics_test metrics_test.cc bifurc::scoring)
