/// @file
/// bifurc.suite and bifurc.sweep (docs/python.md): a suite's runs in memory with the metrics
/// `bifurc suite` keeps (tools/studies/suite.h), and a sweep run into its folder as `bifurc sweep` does
/// (tools/studies/sweep.h; the Python side reads its tables back).

#include "pipeline/scoring/scoring.h"
#include "tools/python/binding.h"
#include "tools/runner/runner.h"
#include "tools/studies/suite.h"
#include "tools/studies/sweep.h"

namespace bifurc::python {

void BindBatch(py::module_& m) {
  m.def(
      "suite",
      [](const std::string& path, const std::vector<std::string>& overrides, int jobs, py::object progress) {
        const Suite suite = LoadSuite(path, overrides);
        std::vector<SuiteRunResult> results = RunJob(progress, [&](Job& job) {
          // The suite as `bifurc suite` runs it (tools/studies/suite.h), each run posted as it ends.
          SuiteRunOptions so;
          so.jobs = jobs;
          so.cancel = &job.cancel;
          so.on_run_done = [&](size_t i, const RunResult&, SuiteRunResult* x) {
            job.Post({{"run", x->run.id}, {"index", i + 1}, {"total", suite.runs.size()},
                      {"seconds", x->seconds}, {"success", x->metrics["success"]}});
          };
          return RunSuite(suite, so);
        });
        py::list runs;
        for (const SuiteRunResult& r : results) {
          py::dict d;
          d["id"] = r.run.id;
          d["label"] = r.run.label;
          d["scenario"] = r.run.scenario_file;
          d["seed"] = r.run.seed;
          d["overrides"] = r.run.overrides;
          d["seconds"] = r.seconds;
          d["metrics"] = JsonToPython(r.metrics);
          runs.append(d);
        }
        py::dict out;
        out["name"] = suite.name;
        out["file"] = suite.file;
        out["runs"] = runs;
        out["aggregate"] = JsonToPython(AggregateMetrics(results));
        return out;
      },
      py::arg("path"), py::arg("overrides"), py::arg("jobs") = 0, py::arg("progress") = py::none());

  m.def(
      "sweep",
      [](const std::string& base, const std::string& out, const std::vector<std::string>& overrides,
         const std::vector<std::string>& params, int random, uint64_t random_seed, const std::string& objective,
         int jobs, bool figures, py::object progress) {
        SweepDefinition d;
        d.base = base;
        d.overrides = overrides;
        d.params = params;
        d.random = random;
        d.random_seed = random_seed;
        SweepOptions o;
        o.jobs = jobs;
        o.objective = objective;
        o.quiet = true;
        o.figures = figures;
        ValidateSweepOptions(o);
        const SweepPlan plan = PlanSweep(d);
        // A KeyboardInterrupt stops the rows running and starts no more; the journal of the
        // rows done makes a rerun resume.
        RunJob(progress, [&](Job& job) {
          o.cancel = &job.cancel;
          RunSweep(plan, out, o);
        });
        return plan.rows();
      },
      py::arg("base"), py::arg("out"), py::arg("overrides"), py::arg("params"), py::arg("random"),
      py::arg("random_seed"), py::arg("objective"), py::arg("jobs"), py::arg("figures"), py::arg("progress"));
}

}  // namespace bifurc::python
