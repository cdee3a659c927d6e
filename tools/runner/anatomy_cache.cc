#include "tools/runner/anatomy_cache.h"

#include <dlfcn.h>
#include <elf.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include "pipeline/core/check.h"
#include "tools/runner/run_options.h"
#include "tools/runner/stage_keys.h"
#include "pipeline/core/yaml_archive.h"
#include "tools/runner/scan_file.h"
#include "tools/runner/text_helpers.h"

namespace bifurc {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Bump when the entry layout changes (the build id covers changes of the code that meshes).
constexpr char kAnatomyMagic[] = "BIFURC-ANATOMY v2\n";
constexpr char kAnatomySuffix[] = ".anatomy";
constexpr char kAnatomyTempMarker[] = ".anatomy.tmp";

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? std::string() : std::string(v);
}

// The GNU build id (hex) of the loaded object holding the phantom code; if it has none, its
// path, size and modification time. Computed once.
struct ObjectSearch {
  uintptr_t address = 0;
  std::string build_id;
  bool found = false;
};

int FindBuildId(struct dl_phdr_info* info, size_t, void* data) {
  auto* search = static_cast<ObjectSearch*>(data);
  bool holds = false;
  for (int i = 0; i < info->dlpi_phnum && !holds; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const uintptr_t lo = info->dlpi_addr + ph.p_vaddr;
    holds = ph.p_type == PT_LOAD && search->address >= lo && search->address < lo + ph.p_memsz;
  }
  if (!holds) return 0;
  search->found = true;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* n = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const char* name = p + sizeof(ElfW(Nhdr));
      const char* desc = name + ((n->n_namesz + 3) & ~3u);
      if (desc + n->n_descsz > end) break;
      if (n->n_type == NT_GNU_BUILD_ID && n->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        for (unsigned k = 0; k < n->n_descsz; ++k) {
          char hex[3];
          std::snprintf(hex, sizeof(hex), "%02x", static_cast<unsigned char>(desc[k]));
          search->build_id += hex;
        }
        return 1;
      }
      p = desc + ((n->n_descsz + 3) & ~3u);
    }
  }
  return 1;
}

const std::string& CodeIdentity() {
  static const std::string id = [] {
    ObjectSearch search;
    search.address = reinterpret_cast<uintptr_t>(&Phantom::FromSurfaces);
    dl_iterate_phdr(FindBuildId, &search);
    if (!search.build_id.empty()) return "build-id " + search.build_id;
    Dl_info info{};
    struct stat st {};
    if (dladdr(reinterpret_cast<void*>(&Phantom::FromSurfaces), &info) != 0 && info.dli_fname != nullptr &&
        ::stat(info.dli_fname, &st) == 0)
      return std::string("file ") + info.dli_fname + " " + std::to_string(st.st_size) + " " +
             std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec);
    return std::string();  // unknown code: no entry can be trusted (the cache is off)
  }();
  return id;
}

void Warn(const std::string& line) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  std::cerr << "bifurc: warning: anatomy cache: " << line << "\n";
}

bool IsEntry(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.size() > std::strlen(kAnatomySuffix) && n.compare(n.size() - std::strlen(kAnatomySuffix), std::string::npos, kAnatomySuffix) == 0;
}
bool IsTemporary(const fs::path& p) { return p.filename().string().find(kAnatomyTempMarker) != std::string::npos; }

// The entry's key: the anatomy stage's own key (what it declares it reads, stage_keys.h) and
// the code that meshed it.
std::string KeyText(const Scenario& s) {
  return std::string(kAnatomyMagic) + "|" + CodeIdentity() + "|" +
         HashHex(KeyOf(Stage::kAnatomy, s, RunOptions{}, StageKeys{}));
}

template <typename T>
void Append(std::string* blob, const T& v) {
  blob->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// The entry: magic, header length, header JSON (key, per-tree counts, truth), per tree its
// vertices and their normals (3 doubles each), its faces (3 int32 each) and their vessel ids
// (int32), a checksum of all before it.
constexpr size_t kVertexBytes = 48, kFaceBytes = 16;

std::string EntryBytes(uint64_t key, const Phantom& phantom, const GroundTruth& truth_L) {
  json trees = json::array();
  for (int i = 0; i < phantom.num_trees(); ++i)
    trees.push_back({phantom.tree_mesh(i).vertices.size(), phantom.tree_mesh(i).faces.size()});
  const std::string header = json{{"key", key}, {"trees", trees}, {"truth", TruthToJson(truth_L)}}.dump();
  std::string blob(kAnatomyMagic);
  Append(&blob, static_cast<uint64_t>(header.size()));
  blob += header;
  for (int i = 0; i < phantom.num_trees(); ++i) {
    const TreeSurface t = phantom.tree_surface(i);
    for (size_t k = 0; k < t.mesh.vertices.size(); ++k)
      for (const Eigen::Vector3d* v : {&t.mesh.vertices[k], &t.vertex_normals[k]})
        for (int d = 0; d < 3; ++d) Append(&blob, (*v)[d]);
    for (size_t k = 0; k < t.mesh.faces.size(); ++k) {
      for (int d = 0; d < 3; ++d) Append(&blob, static_cast<int32_t>(t.mesh.faces[k][d]));
      Append(&blob, static_cast<int32_t>(t.face_vessel_ids[k]));
    }
  }
  Append(&blob, HashText(blob));
  return blob;
}

// Reads an entry of `key`; false with `why` set when the file is not one (truncated, corrupt,
// another key). Throws nothing.
bool ReadEntry(const std::string& path, uint64_t key, const PhantomScene& scene, const MeshExtent& extent,
               std::unique_ptr<const Phantom>* phantom, GroundTruth* truth_L, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot be read";
    return false;
  }
  const std::string blob((std::istreambuf_iterator<char>(in)), {});
  const size_t magic = std::strlen(kAnatomyMagic);
  if (blob.size() < magic + 16 || blob.compare(0, magic, kAnatomyMagic) != 0) {
    *why = "is not an anatomy entry of this version (" + std::to_string(blob.size()) + " bytes)";
    return false;
  }
  uint64_t sum = 0;
  std::memcpy(&sum, blob.data() + blob.size() - 8, 8);
  if (HashText(std::string_view(blob.data(), blob.size() - 8)) != sum) {
    *why = "fails its checksum (truncated or corrupt)";
    return false;
  }
  uint64_t len = 0;
  std::memcpy(&len, blob.data() + magic, 8);
  try {
    if (len > blob.size() - magic - 16) throw std::runtime_error("header length");
    const json h = json::parse(blob.substr(magic + 8, len));
    if (h.at("key").get<uint64_t>() != key) {
      *why = "holds another anatomy";
      return false;
    }
    const json& counts = h.at("trees");
    std::vector<TreeSurface> trees(counts.size());
    const char* p = blob.data() + magic + 8 + len;
    const char* end = blob.data() + blob.size() - 8;
    auto read_int = [&p] {
      int32_t v;
      std::memcpy(&v, p, 4);
      p += 4;
      return static_cast<int>(v);
    };
    for (size_t i = 0; i < counts.size(); ++i) {
      const size_t nv = counts.at(i).at(0).get<size_t>(), nf = counts.at(i).at(1).get<size_t>();
      const size_t left = static_cast<size_t>(end - p);
      if (nv > left / kVertexBytes || nf > (left - nv * kVertexBytes) / kFaceBytes)
        throw std::runtime_error("mesh sizes");
      TreeSurface& t = trees[i];
      t.mesh.vertices.resize(nv);
      t.vertex_normals.resize(nv);
      for (size_t k = 0; k < nv; ++k, p += kVertexBytes) {
        std::memcpy(t.mesh.vertices[k].data(), p, 24);
        std::memcpy(t.vertex_normals[k].data(), p + 24, 24);
      }
      t.mesh.faces.resize(nf);
      t.face_vessel_ids.resize(nf);
      for (size_t k = 0; k < nf; ++k) {
        for (int d = 0; d < 3; ++d) t.mesh.faces[k][d] = read_int();
        t.face_vessel_ids[k] = read_int();
      }
    }
    if (p != end) throw std::runtime_error("trailing bytes");
    *truth_L = TruthFromJson(h.at("truth"));
    *phantom = std::make_unique<const Phantom>(Phantom::FromSurfaces(scene, extent, std::move(trees)));
    return true;
  } catch (const std::exception& e) {
    *why = std::string("is malformed (") + e.what() + ")";
    return false;
  }
}

// Writes the entry atomically (a temporary file of this process and thread, then a rename);
// false with `why` set if it could not.
bool WriteEntry(const std::string& path, const std::string& bytes, std::string* why) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      out.flush();
      out.close();
    }
    if (!out) {
      *why = std::strerror(errno);
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    *why = ec.message();
    std::error_code ignored;
    fs::remove(tmp, ignored);
    return false;
  }
  return true;
}

}  // namespace

GroundTruth AnatomyTruthOf(const Scenario& s, const DrawnScene& drawn) {
  return ComputeGroundTruth(drawn.scene, {s.phantom.insertion_range_mm[0] * 1e-3, s.phantom.insertion_range_mm[1] * 1e-3},
                            s.phantom.insertion_step_mm * 1e-3);
}

namespace {

// Meshes the trees while the (analytic) ground truth is computed in a thread.
void Build(const Scenario& s, MeshedAnatomy* a, const std::atomic<bool>* cancel) {
  std::exception_ptr truth_error;
  std::thread truth_thread([&]() {
    try {
      a->truth_L = AnatomyTruthOf(s, a->drawn);
    } catch (...) {
      truth_error = std::current_exception();
    }
  });
  try {
    a->phantom = std::make_unique<const Phantom>(Phantom::Build(a->drawn.scene, s.phantom.mesh, a->extent, cancel));
  } catch (...) {
    truth_thread.join();
    throw;
  }
  truth_thread.join();
  if (truth_error) std::rethrow_exception(truth_error);
}

}  // namespace

AnatomyCacheSettings AnatomyCacheSettings::FromEnvironment() {
  AnatomyCacheSettings c;
  const std::string on = Env("BIFURC_CACHE");
  if (!on.empty() && on != "on" && on != "off")
    throw InputError("BIFURC_CACHE: must be on or off (got '" + on + "')");
  const std::string max_mb = Env("BIFURC_CACHE_MAX_MB");
  if (!max_mb.empty()) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long mb = std::strtoull(max_mb.c_str(), &end, 10);
    if (end == max_mb.c_str() || *end != '\0' || errno != 0 || max_mb[0] == '-' || mb > (uint64_t{1} << 40))
      throw InputError("BIFURC_CACHE_MAX_MB: must be a whole number of megabytes (got '" + max_mb + "')");
    c.max_bytes = static_cast<uint64_t>(mb) << 20;
  }
  if (on == "off" || CodeIdentity().empty()) return c;
  std::string root = Env("BIFURC_CACHE_DIR");
  if (root.empty()) {
    const std::string xdg = Env("XDG_CACHE_HOME");
    const std::string home = Env("HOME");
    if (!xdg.empty() && xdg[0] == '/')
      root = xdg + "/bifurc";
    else if (!home.empty())
      root = home + "/.cache/bifurc";
  }
  if (!root.empty()) c.dir = root + "/anatomy";
  return c;
}

std::string AnatomyEntryName(const Scenario& s) {
  return HashHex(HashText(KeyText(s))) + kAnatomySuffix;
}

MeshedAnatomy LoadOrBuildAnatomy(const Scenario& s, const AnatomyCacheSettings& cache,
                                 const std::atomic<bool>* cancel) {
  MeshedAnatomy a;
  a.drawn = MakeFemoralScene(s.phantom, s.seed);
  a.extent = ScanMeshExtent(s);
  if (cache.dir.empty()) {
    Build(s, &a, cancel);
    return a;
  }
  const uint64_t key = HashText(KeyText(s));
  a.entry = cache.dir + "/" + HashHex(key) + kAnatomySuffix;
  std::error_code ec;
  if (fs::exists(a.entry, ec)) {
    std::string why;
    if (ReadEntry(a.entry, key, a.drawn.scene, a.extent, &a.phantom, &a.truth_L, &why)) {
      a.source = AnatomySource::kCache;
      fs::last_write_time(a.entry, fs::file_time_type::clock::now(), ec);  // recently used
      return a;
    }
    Warn(a.entry + " " + why + "; rebuilt");
    a.source = AnatomySource::kRebuilt;
  }
  Build(s, &a, cancel);
  std::string why;
  if (WriteEntry(a.entry, EntryBytes(key, *a.phantom, a.truth_L), &why))
    TrimAnatomyCache(cache.dir, cache.max_bytes);
  else
    Warn("cannot write " + a.entry + " (" + why + "); the anatomy was built without it");
  return a;
}

AnatomyCacheUsage AnatomyCacheUsageOf(const std::string& dir) {
  AnatomyCacheUsage u;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const bool entry = IsEntry(it->path()), temporary = IsTemporary(it->path());
    if (!entry && !temporary) continue;
    std::error_code size_ec;
    const uintmax_t size = fs::file_size(it->path(), size_ec);
    if (size_ec) continue;  // removed meanwhile
    (entry ? u.entries : u.temporary) += 1;
    u.bytes += size;
  }
  return u;
}

AnatomyCacheUsage ClearAnatomyCache(const std::string& dir) {
  AnatomyCacheUsage removed;
  std::error_code ec;
  std::vector<fs::path> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (IsEntry(it->path()) || IsTemporary(it->path())) files.push_back(it->path());
  for (const fs::path& f : files) {
    std::error_code size_ec, rm_ec;
    const uintmax_t size = fs::file_size(f, size_ec);
    if (fs::remove(f, rm_ec) && !rm_ec) {
      (IsEntry(f) ? removed.entries : removed.temporary) += 1;
      if (!size_ec) removed.bytes += size;
    }
  }
  return removed;
}

void TrimAnatomyCache(const std::string& dir, uint64_t max_bytes) {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    uintmax_t size;
  };
  std::vector<Entry> entries;
  uint64_t total = 0;
  std::error_code ec;
  const auto stale = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (IsTemporary(it->path())) {
      // A writer killed mid-write leaves its temporary file; a live one renames it in seconds.
      std::error_code t_ec, rm_ec;
      if (fs::last_write_time(it->path(), t_ec) < stale && !t_ec) fs::remove(it->path(), rm_ec);
      continue;
    }
    if (!IsEntry(it->path())) continue;
    std::error_code e1, e2;
    const uintmax_t size = fs::file_size(it->path(), e1);
    const fs::file_time_type used = fs::last_write_time(it->path(), e2);
    if (e1 || e2) continue;
    entries.push_back({it->path(), used, size});
    total += size;
  }
  if (total <= max_bytes) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.used != b.used ? a.used < b.used : a.path < b.path;
  });
  for (const Entry& e : entries) {
    if (total <= max_bytes) break;
    std::error_code rm_ec;
    fs::remove(e.path, rm_ec);  // another process may have removed it first
    total -= e.size;
  }
}

}  // namespace bifurc
