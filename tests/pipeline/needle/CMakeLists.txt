# tests for pipeline/needle/ (the plan) and the needle's outcome (pipeline/scoring/needle_outcome.h), on analytic tubes
bifurc_add_test(needle_plan_test needle_plan_test.cc bifurc::pipeline bifurc::needle bifurc::sim)
