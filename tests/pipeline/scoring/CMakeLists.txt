# tests for pipeline/scoring/ (truth files and scores)
bifurc_add_test(scoring_test scoring_test.cc bifurc::pipeline)
