#pragma once
/// @file
/// Scenario section `method`: which method finds the bifurcations and the insertion point of a
/// sweep. BIFURC (the default) is this library; `command` runs an outside program on the
/// recorded sweep folder and reads its predictions.json; `python` calls a function the Python
/// module was given (outside_method.h, docs/your-method.md). Data only.

#include <string>
#include <vector>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// The method. Each value has its entry (YAML name, what it reads, how it runs) in the method
/// table, pipeline/method/outside_method.h, which also gives the YAML names.
enum class MethodBackendKind {
  kBifurc,   ///< BIFURC: erosion, detection, tracking, merging, bifurcations (pipeline.h)
  kCommand,  ///< an outside program on the recorded sweep folder, writing predictions.json
  kPython,   ///< a Python function given to bifurc.run(..., method=fn)
};
/// The YAML names, from the method table (outside_method.cc).
template <>
struct EnumNames<MethodBackendKind> {
  static const std::vector<std::pair<MethodBackendKind, const char*>>& Get();
};

/// Scenario section `method`.
struct MethodConfig {
  MethodBackendKind backend = MethodBackendKind::kBifurc;
  /// command: the program and its arguments (run without a shell, once per sweep), with the
  /// placeholders $IN (the recorded sweep folder) and $OUT (the folder to write predictions.json into).
  std::vector<std::string> command;
  double command_timeout_s = 600;  ///< command: killed with its process group when it runs longer

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("backend", &backend,
             "the method: bifurc (this library) | command (an outside program) | python (a function given to "
             "bifurc.run(..., method=fn)); docs/your-method.md");
    a->Visit("command", &command,
             "command: the method's argv, run without a shell once per sweep on the recorded sweep folder $IN, "
             "writing $OUT/predictions.json (docs/your-method.md)");
    a->Visit("command_timeout_s", &command_timeout_s, "command: seconds before it is killed with its process group",
             Range::LeftOpen(0, 86400).Because("a day: a command that runs longer on one sweep has hung"));
  }
};

}  // namespace bifurc
