#pragma once
/// @file
/// INTERNAL to sim/robot (includes mujoco.h; public headers of sim/robot stay MuJoCo-free).
/// RAII handles for mjModel/mjData, loading MJCF from a string, and the error/warning handlers
/// that turn MuJoCo's messages into exceptions and diagnostics (never stdin, never
/// MUJOCO_LOG.TXT).

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace bifurc::mujoco_support {

/// Thrown when MuJoCo calls its error handler (mju_error) or reports a simulation warning that
/// invalidates the run.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// The address of `name` in libmujoco, which is loaded on the first call (mujoco_lazy.cc);
/// throws MujocoError naming the library if it cannot be loaded or lacks the symbol.
void* MujocoSymbol(const char* name);

/// Installs the handlers once per process: mju_user_error throws MujocoError, mju_user_warning
/// appends to a thread-local list (TakeWarnings).
void InstallHandlers();

/// Warnings MuJoCo printed since the last call (and clears them).
std::vector<std::string> TakeWarnings();

/// Compiles MJCF text; a compile error is a MujocoError with MuJoCo's message.
ModelPtr LoadModelFromString(const std::string& mjcf);

/// mj_makeData with a null check.
DataPtr MakeData(const mjModel* m);

/// Id of a named element; a missing name is a logic error (the scene always has it).
int RequireId(const mjModel* m, mjtObj type, const char* name);

/// Throws MujocoError if any of MuJoCo's simulation warnings (d->warning) fired, naming it and
/// the simulation time.
void CheckWarnings(const mjData* d);

}  // namespace bifurc::mujoco_support
