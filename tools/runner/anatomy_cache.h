#pragma once
/// @file
/// The on-disk anatomy cache: a scenario's meshed phantom and ground truth, kept between
/// processes so that `run`, `suite`, `sweep`, `dataset`, `export`, `phantom` and the Python
/// module mesh an anatomy once per machine, not once per process.
///
/// Where: `$BIFURC_CACHE_DIR/anatomy/`, else `$XDG_CACHE_HOME/bifurc/anatomy/`, else
/// `~/.cache/bifurc/anatomy/`. `BIFURC_CACHE=off` turns it off; `BIFURC_CACHE_MAX_MB` bounds
/// its size (default 1024: the least recently used entries go first). `bifurc cache` shows it,
/// `bifurc cache --clear` empties it (docs/benchmarks.md "Anatomy cache").
///
/// An entry is keyed by the code that meshed it (the GNU build id of the binary holding the
/// phantom code, so a rebuilt mesher never reads an older mesh), the seed, the scenario's
/// phantom section and the meshed y_L extent. It holds every tree mesh exactly (doubles as
/// their bytes) and the ground truth (exact JSON), with a checksum. Writers write a temporary
/// file and rename it into place, so concurrent processes never read a partial entry; an entry
/// that is truncated, corrupt or of another key is rebuilt, with one warning line on stderr.
/// An unwritable cache costs the speed only: one warning line, and the anatomy is built.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "tools/runner/scenario.h"

namespace bifurc {

/// Where the cache is and how large it may grow.
struct AnatomyCacheSettings {
  std::string dir;  ///< the folder of the entries; empty: no cache
  uint64_t max_bytes = uint64_t{1024} << 20;

  /// From BIFURC_CACHE, BIFURC_CACHE_DIR, XDG_CACHE_HOME, HOME and BIFURC_CACHE_MAX_MB (above).
  /// @throws InputError for a BIFURC_CACHE or BIFURC_CACHE_MAX_MB it cannot read, naming it.
  static AnatomyCacheSettings FromEnvironment();
};

/// How an anatomy was obtained.
enum class AnatomySource {
  kBuilt,        ///< meshed here (no cache, or no entry yet); stored when the cache is on
  kCache,        ///< read from an intact entry
  kRebuilt,      ///< the entry was unreadable (truncated, corrupt): meshed again and rewritten
};

/// A scenario's anatomy: what the runner's anatomy stage and `bifurc phantom` need.
struct MeshedAnatomy {
  DrawnScene drawn;
  MeshExtent extent;                       ///< ScanMeshExtent of the scenario
  std::unique_ptr<const Phantom> phantom;  ///< meshed over `extent`
  GroundTruth truth_L;
  AnatomySource source = AnatomySource::kBuilt;
  std::string entry;                       ///< the entry's file (empty without a cache)
};

/// Scenario s's anatomy: the drawn scene, its phantom meshed over ScanMeshExtent(s) and its
/// ground truth. From the cache when it holds an intact entry for them, else built (the truth
/// in a thread while the trees are meshed) and stored. Same result either way, bit for bit.
/// `cancel` (may be null) stops the meshing: PhantomBuildCancelled (phantoms/phantom.h).
MeshedAnatomy LoadOrBuildAnatomy(const Scenario& s, const AnatomyCacheSettings& cache,
                                 const std::atomic<bool>* cancel = nullptr);

/// The ground truth in L of scenario s's drawn anatomy (phantom.insertion_range_mm and
/// insertion_step_mm), analytic: it needs no mesh.
GroundTruth AnatomyTruthOf(const Scenario& s, const DrawnScene& drawn);

/// The entry file name (16 hex digits + ".anatomy") of scenario s's anatomy.
std::string AnatomyEntryName(const Scenario& s);

/// What a cache folder holds: entries (and stray temporary files) and their bytes.
struct AnatomyCacheUsage {
  int entries = 0;
  int temporary = 0;  ///< temporary files of writers (running, or killed mid-write)
  uint64_t bytes = 0;
};
AnatomyCacheUsage AnatomyCacheUsageOf(const std::string& dir);

/// Removes every entry and temporary file of the cache folder (nothing else); what it removed.
AnatomyCacheUsage ClearAnatomyCache(const std::string& dir);

/// Removes least recently used entries until the folder holds at most `max_bytes` (an entry
/// just written counts as used now; with `max_bytes` 0 nothing is kept), and temporary files
/// over an hour old (of writers killed mid-write). Entries another process removes first are
/// skipped.
void TrimAnatomyCache(const std::string& dir, uint64_t max_bytes);

}  // namespace bifurc
