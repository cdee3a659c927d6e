/// @file
/// MuJoCo, loaded with dlopen on its first use: linked normally, libmujoco and what it pulls in
/// (X11, GLX, qhull, lodepng, tinyxml2, ccd: 13 libraries, about 3 ms) would load at the start
/// of every bifurc command and `import bifurc`, and only robot scans and calibrations use it.
/// The MuJoCo functions sim/robot calls are defined here, with mujoco.h's signatures, as
/// forwarders to the library's own (looked up once); the two handler pointers are reached
/// through MujocoSymbol (mujoco_support.cc). A program that links libmujoco itself (the
/// OSMesa renderer, a test) gets the same functions: dlopen returns the loaded library.

#include <string>

#include "pipeline/core/lazy_library.h"
#include "sim/robot/internal/mujoco_support.h"

namespace bifurc::mujoco_support {

void* MujocoSymbol(const char* name) {
  static const LazyLibrary lib(BIFURC_LIBMUJOCO_SONAME);
  if (!lib.loaded()) throw MujocoError("cannot load MuJoCo (" BIFURC_LIBMUJOCO_SONAME "): " + lib.error());
  void* symbol = lib.Symbol(name);
  if (symbol == nullptr) throw MujocoError(std::string("MuJoCo (" BIFURC_LIBMUJOCO_SONAME ") has no ") + name);
  return symbol;
}

}  // namespace bifurc::mujoco_support

namespace {
template <typename F>
F ResolveMujoco(const char* name) {
  return reinterpret_cast<F>(bifurc::mujoco_support::MujocoSymbol(name));
}
}  // namespace

// Each forwarder resolves its function on its first call (thread-safe static initialisation).
#define BIFURC_MJ_FORWARD(ret, name, params, args)                     \
  extern "C" ret name params {                                         \
    static const auto fn = ResolveMujoco<decltype(&::name)>(#name);          \
    return fn args;                                                    \
  }

BIFURC_MJ_FORWARD(void, mj_comPos, (const mjModel* m, mjData* d), (m, d))
BIFURC_MJ_FORWARD(void, mj_contactForce, (const mjModel* m, const mjData* d, int id, mjtNum result[6]),
                  (m, d, id, result))
BIFURC_MJ_FORWARD(void, mj_defaultVFS, (mjVFS * vfs), (vfs))
BIFURC_MJ_FORWARD(void, mj_deleteVFS, (mjVFS * vfs), (vfs))
BIFURC_MJ_FORWARD(int, mj_findFileVFS, (const mjVFS* vfs, const char* filename), (vfs, filename))
BIFURC_MJ_FORWARD(void, mj_forward, (const mjModel* m, mjData* d), (m, d))
BIFURC_MJ_FORWARD(void, mj_fwdPosition, (const mjModel* m, mjData* d), (m, d))
BIFURC_MJ_FORWARD(void, mj_jacSite, (const mjModel* m, const mjData* d, mjtNum* jacp, mjtNum* jacr, int site),
                  (m, d, jacp, jacr, site))
BIFURC_MJ_FORWARD(void, mj_kinematics, (const mjModel* m, mjData* d), (m, d))
BIFURC_MJ_FORWARD(mjModel*, mj_loadXML, (const char* filename, const mjVFS* vfs, char* error, int error_sz),
                  (filename, vfs, error, error_sz))
BIFURC_MJ_FORWARD(mjData*, mj_makeData, (const mjModel* m), (m))
BIFURC_MJ_FORWARD(int, mj_makeEmptyFileVFS, (mjVFS * vfs, const char* filename, int filesize),
                  (vfs, filename, filesize))
BIFURC_MJ_FORWARD(int, mj_name2id, (const mjModel* m, int type, const char* name), (m, type, name))
BIFURC_MJ_FORWARD(void, mj_deleteData, (mjData * d), (d))
BIFURC_MJ_FORWARD(void, mj_deleteModel, (mjModel * m), (m))
BIFURC_MJ_FORWARD(void, mj_step1, (const mjModel* m, mjData* d), (m, d))
BIFURC_MJ_FORWARD(void, mj_step2, (const mjModel* m, mjData* d), (m, d))

#undef BIFURC_MJ_FORWARD
