/// @file
/// The extension module `bifurc._bifurc` (docs/python.md): the errors, scenarios, the key
/// reference and the stage cache here; runs, detection, phantoms, suites and sweeps, and the
/// training stream in the other binding files. The public API is the pure-Python package around
/// it (tools/python/bifurc/__init__.py); this module is its engine.

#include "pipeline/core/check.h"
#include "tools/python/binding.h"
#include "tools/runner/runner.h"

namespace bifurc::python {

namespace {
// bifurc._errors._make (the InputError of a message), set when the package is imported; until
// then a plain ValueError.
PyObject* g_make_error = nullptr;

py::dict StageKeysDict(const Scenario& s) {
  const StageKeys k = KeysOf(s);
  py::dict d;
  for (const StageDeclaration& decl : StageDeclarations())
    if (decl.stage != Stage::kErosion) d[decl.name.c_str()] = HashHex(k[decl.stage]);
  return d;
}

py::list Keys() {
  py::dict defaults;
  const Scenario s{};
  PyFlatWriter::Write(s, "", &defaults);
  py::list rows;
  for (const KeyDoc& k : KeyDocWriter::List(Scenario{}, "")) {
    py::dict row;
    row["key"] = k.key;
    row["type"] = k.type;
    row["default"] = defaults.contains(k.key) ? py::object(defaults[py::str(k.key)]) : py::object(py::none());
    row["default_text"] = k.default_value;
    row["allowed"] = k.allowed;
    row["doc"] = k.doc;
    rows.append(row);
  }
  return rows;
}
}  // namespace

}  // namespace bifurc::python

PYBIND11_MODULE(_bifurc, m) {
  using namespace bifurc;
  using namespace bifurc::python;
  m.doc() = "The C++ engine of the bifurc package (docs/python.md); use `import bifurc`.";
  m.attr("__version__") = "0.1.0";

  // Errors: the library's InputError (a one-line message naming file:line:col, key and value)
  // becomes bifurc.InputError, a ValueError; a cancelled run never reaches Python (the pending
  // KeyboardInterrupt or callback exception is raised instead).
  m.def("_set_error_factory", [](py::object make) {
    Py_INCREF(make.ptr());  // kept for the life of the process
    g_make_error = make.ptr();
  });
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      if (!g_make_error) {
        PyErr_SetString(PyExc_ValueError, e.what());
        return;
      }
      PyObject* exc = PyObject_CallFunction(g_make_error, "s", e.what());
      if (!exc) return;  // the factory's own error is raised
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc)), exc);
      Py_DECREF(exc);
    }
  });

  py::class_<PyScenario>(m, "Scenario", "A resolved scenario (use bifurc.scenario)")
      .def_property_readonly("seed", [](const PyScenario& s) { return s.value.seed; })
      .def_property_readonly("name", [](const PyScenario& s) { return s.name; })
      .def_property_readonly("overrides", [](const PyScenario& s) { return s.overrides; })
      .def("to_dict", [](const PyScenario& s) { return PyWriter::Write(s.value); })
      .def("yaml", [](const PyScenario& s) { return ScenarioToYaml(s.value); })
      .def("stage_keys", [](const PyScenario& s) { return StageKeysDict(s.value); })
      .def("validate", [](const PyScenario& s) { ValidateForRun(s.value); });
  m.def("load_scenario", &LoadPyScenario, py::arg("path"), py::arg("overrides"));
  m.def("scenario_from_dict", &PyScenarioFromDict, py::arg("document"), py::arg("name"), py::arg("overrides"));
  m.def("with_overrides", &WithOverrides, py::arg("scenario"), py::arg("overrides"));
  m.def("keys", &Keys);

  py::class_<StageCache>(m, "StageCache", "Stage outputs shared between runs (tools/runner/runner.h)")
      .def(py::init<size_t>(), py::arg("capacity") = 64);

  BindRun(m);
  BindDetect(m);
  BindPhantom(m);
  BindBatch(m);
  BindStream(m);
}
