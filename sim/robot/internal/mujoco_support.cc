#include "sim/robot/internal/mujoco_support.h"

#include <cstring>
#include <mutex>
#include <sstream>

#include "pipeline/core/check.h"

namespace bifurc::mujoco_support {

namespace {
thread_local std::vector<std::string> g_warnings;

void ErrorHandler(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }
void WarningHandler(const char* msg) { g_warnings.emplace_back(msg); }

const char* WarningName(int i) {
  switch (i) {
    case mjWARN_INERTIA: return "inertia";
    case mjWARN_CONTACTFULL: return "contact buffer full";
    case mjWARN_CNSTRFULL: return "constraint buffer full";
    case mjWARN_VGEOMFULL: return "visual geom buffer full";
    case mjWARN_BADQPOS: return "bad qpos";
    case mjWARN_BADQVEL: return "bad qvel";
    case mjWARN_BADQACC: return "bad qacc (simulation unstable)";
    case mjWARN_BADCTRL: return "bad ctrl";
    default: return "unknown";
  }
}
}  // namespace

void InstallHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    // The library's own handler pointers (MuJoCo is loaded on first use: mujoco_lazy.cc).
    using Handler = void (*)(const char*);
    *static_cast<Handler*>(MujocoSymbol("mju_user_error")) = ErrorHandler;
    *static_cast<Handler*>(MujocoSymbol("mju_user_warning")) = WarningHandler;
  });
}

std::vector<std::string> TakeWarnings() {
  std::vector<std::string> out;
  out.swap(g_warnings);
  return out;
}

ModelPtr LoadModelFromString(const std::string& mjcf) {
  InstallHandlers();
  // A heap VFS holding one in-memory file (mjVFS is several MB).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "bifurc_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(mjcf.size())) != 0)
    throw MujocoError("MuJoCo: cannot create the in-memory scene file");
  const int idx = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[idx], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw MujocoError(std::string("MuJoCo: scene does not compile: ") + error);
  return ModelPtr(m);
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw MujocoError("MuJoCo: mj_makeData failed");
  return DataPtr(d);
}

int RequireId(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  BIFURC_CHECK_MSG(id >= 0, "scene has no element named " << name);
  return id;
}

void CheckWarnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    // Inertia and visual-buffer warnings do not invalidate the dynamics.
    if (i == mjWARN_VGEOMFULL) continue;
    if (d->warning[i].number > 0) {
      std::ostringstream os;
      os << "MuJoCo warning at t = " << d->time << " s: " << WarningName(i) << " (info "
         << d->warning[i].lastinfo << ")";
      throw MujocoError(os.str());
    }
  }
}

}  // namespace bifurc::mujoco_support
