#pragma once
/// @file
/// A meshed phantom: the read-only model every simulator and score queries. Built once from a
/// PhantomScene (phantoms/scene.h): each vessel tree's implicit function (vessel_tree.h) is
/// meshed by CGAL into one closed, oriented (outward normals) triangle surface, and AABB trees
/// and inside tests are built over the meshes. Tissue layers, bone and plaques stay analytic
/// (planes and spheres). CGAL is private to the implementation.
///
/// Frame L and units: docs/frames.md; every length in metres. Immutable after Build; all
/// queries are const and thread-safe.
///
/// The label mask and the ray queries use the same triangle surfaces, so a scanline cast with
/// CastRay enters and leaves a lumen exactly where LabelMask switches labels.

#include <Eigen/Geometry>
#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "phantoms/phantom_config.h"
#include "phantoms/scene.h"
#include "phantoms/triangle_mesh.h"

namespace bifurc {

class TreeField;  // phantoms/vessel_tree.h

/// What kind of thing a structure id names.
enum class StructureKind { kVessel, kLayer, kBone, kPlaque };
BIFURC_ENUM_NAMES(StructureKind, {StructureKind::kVessel, "vessel"},
                  {StructureKind::kLayer, "layer"}, {StructureKind::kBone, "bone"},
                  {StructureKind::kPlaque, "plaque"});

/// One structure of the phantom, by id (docs/phantoms.md).
struct StructureInfo {
  int id = 0;
  std::string name;
  StructureKind kind = StructureKind::kVessel;
  std::string material;
  int tree = -1;                           ///< vessel tree index for vessels, else -1
  VesselKind vessel_kind = VesselKind::kArtery;  ///< meaningful for vessels only
};

/// One surface crossing of a ray.
struct RayHit {
  double distance_m = 0;                               ///< along the unit direction, > 0
  Eigen::Vector3d point_L = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_L = Eigen::Vector3d::Zero();  ///< unit outward normal of the structure
  int structure_id = 0;  ///< vessel id (of the hit face), layer id, bone or plaque id
  int tree = -1;         ///< vessel tree index, -1 for layers, bone, plaques
  bool entering = false; ///< true if the ray passes from outside the structure to inside
};

/// Which surfaces a ray query reports.
enum RayTargets : unsigned {
  kRayVessels = 1u,
  kRayLayers = 2u,
  kRayBones = 4u,
  kRayPlaques = 8u,
  kRayAll = 15u,
};

/// A closed cross-section curve of one vessel tree with a plane.
struct CrossSectionCurve {
  int tree = -1;          ///< vessel tree index
  int vessel_id = 0;      ///< vessel nearest to the curve's centroid
  std::vector<Eigen::Vector3d> points_L;  ///< closed polyline (first point not repeated), m
  double area_m2 = 0;     ///< enclosed area in the plane
};


/// The part of a scene to mesh, along y_L (m, frame L): for a scan, the range its image planes
/// can reach. Each vessel tree is meshed cut a margin beyond the range (TreeField::cut_margin_m:
/// 2 x its largest semi-axis + 3 x blend + 2 mm), so that inside the range its surface is that
/// of the whole tree; the cut ends are closed by rounded caps outside the range, and a tree
/// whose junction lies beyond the margin may mesh as several components. Outside the range
/// every query (rays, labels, inside tests, distances) sees the cut meshes. The default is the
/// whole scene.
struct MeshExtent {
  double y_min_m = -std::numeric_limits<double>::infinity();
  double y_max_m = std::numeric_limits<double>::infinity();
  /// True for the default: no cut.
  bool IsWhole() const;
};

/// Thrown by Phantom::Build when its cancel flag was set.
class PhantomBuildCancelled : public std::runtime_error {
 public:
  PhantomBuildCancelled() : std::runtime_error("the phantom build was cancelled") {}
};

/// One meshed vessel tree as Build derives it: the mesh, the unit outward lumen normal at each
/// vertex (the tree field's gradient) and the vessel id of each face.
struct TreeSurface {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> vertex_normals;
  std::vector<int> face_vessel_ids;
};

/// The meshed, queryable phantom.
class Phantom {
 public:
  /// Meshes every tree (its part in `extent`) with `mesh` resolution and builds the query
  /// structures. Deterministic: the same scene, settings and extent give the same mesh bytes,
  /// in one process or in several, whatever the number of threads (the trees are meshed in
  /// parallel when more than one processor is usable).
  /// `cancel` (may be null): when another thread sets it, meshing stops within a few
  /// milliseconds and Build throws PhantomBuildCancelled.
  /// @throws std::logic_error if CGAL produces an empty or open mesh (a bug or an impossible
  /// resolution), or for an empty extent.
  static Phantom Build(const PhantomScene& scene, const MeshConfig& mesh,
                       const MeshExtent& extent = MeshExtent{},
                       const std::atomic<bool>* cancel = nullptr);

  /// The phantom Build makes, from the tree surfaces a Build of the same scene, mesh settings
  /// and extent made before (tree_surface(i) for each tree, e.g. kept in an on-disk cache): the
  /// query structures are built over them and no tree is meshed. Given Build's surfaces, every
  /// query answers as on the phantom Build returned, bit for bit. Empty normals or vessel ids
  /// are computed from the trees' fields, as Build does.
  /// @throws std::logic_error if the count does not match the scene's trees, a mesh is empty, a
  /// face names a vertex the mesh lacks, or normals / ids do not match the vertices / faces.
  static Phantom FromSurfaces(const PhantomScene& scene, const MeshExtent& extent,
                              std::vector<TreeSurface> trees);

  Phantom(Phantom&&) noexcept;
  Phantom& operator=(Phantom&&) noexcept;
  ~Phantom();

  const PhantomScene& scene() const;
  /// The extent the trees were meshed for (Build).
  const MeshExtent& mesh_extent() const;
  /// Every structure (vessels, layers, bones, plaques), ordered by id.
  const std::vector<StructureInfo>& structures() const;
  /// The structure with `id`; throws std::logic_error if there is none.
  const StructureInfo& structure(int id) const;
  /// Triangle surface of tree `i` (outward oriented), metres in L.
  const TriangleMesh& tree_mesh(int i) const;
  /// Per face of tree_mesh(i): the id of the vessel that face belongs to.
  const std::vector<int>& face_vessel_ids(int i) const;
  /// Tree i's mesh with its per-vertex lumen normals and per-face vessel ids (a copy): what
  /// FromSurfaces needs to rebuild this phantom without meshing or field queries.
  TreeSurface tree_surface(int i) const;
  int num_trees() const;
  /// Axis-aligned bounds of every vessel mesh (m, frame L).
  Eigen::AlignedBox3d vessel_bounds() const;

  /// Every surface crossing along origin_L + s * dir_L for 0 < s <= max_distance_m, sorted by
  /// distance, duplicates (a ray through a shared mesh edge or vertex) removed. `dir_L` need not
  /// be unit; distances are in metres along its normalised direction. A vessel crossing lies on
  /// its tree's lumen surface (the tree field's zero set) to 0.1 um: the mesh crossing moved
  /// along the ray onto it (docs/phantoms.md). `tree` >= 0: of the vessel trees only that one.
  std::vector<RayHit> CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L,
                              double max_distance_m, unsigned targets = kRayAll, int tree = -1) const;

  /// A hint for speed, never for results: the calling thread's next ray queries (CastRay,
  /// LabelMask, which calls it itself) lie in the image plane z_I = 0 of X_LI and run along
  /// y_I, as a frame's scanlines do. The triangles crossing that plane are then indexed by
  /// their x_I extent (one CGAL traversal per tree), and such a ray tests only the few that can
  /// meet it; other rays use the AABB trees. The hits are the same, in the same order.
  void PrepareSlice(const Eigen::Isometry3d& X_LI) const;
  /// Turns the slice index on or off for the calling thread (default on; off, PrepareSlice does
  /// nothing): the tests compare the hits and masks of both.
  static void UseSliceIndex(bool enabled);

  /// True if p_L is inside any vessel lumen (CGAL Side_of_triangle_mesh on the meshes).
  bool Inside(const Eigen::Vector3d& p_L) const;
  /// Vessel id at p_L (the nearest vessel of the tree containing it), 0 outside every lumen.
  int LabelAt(const Eigen::Vector3d& p_L) const;
  /// Material at p_L: lumen, else plaque, else bone, else the tissue layer (above the skin:
  /// "air").
  const std::string& MaterialAt(const Eigen::Vector3d& p_L) const;
  /// Signed distance (m) from p_L to the nearest vessel mesh surface: < 0 inside a lumen.
  double SignedDistance(const Eigen::Vector3d& p_L) const;

  /// Cross-section curves of every tree with the plane through point_L with normal normal_L
  /// (CGAL Polygon_mesh_slicer); open polylines (a plane through a mesh end) are dropped.
  std::vector<CrossSectionCurve> CrossSection(const Eigen::Vector3d& point_L,
                                              const Eigen::Vector3d& normal_L) const;

  /// Exact per-vessel label mask of an image plane. Image frame I: x_I along u (lateral, to the
  /// right in the image), y_I along v (axial, down in the image), z_I = x_I x y_I; pixel (u, v)
  /// is the point (u * spacing_lateral_m, v * spacing_axial_m, 0) of I, i.e. the origin of I is
  /// the centre of the top-left pixel. Returns CV_16UC1, height_px rows by width_px columns,
  /// holding the vessel id whose lumen contains each pixel centre (0 background). Computed by
  /// casting one ray per column down y_I against the same meshes as CastRay.
  /// @pre width_px, height_px > 0, spacings > 0 (checked).
  cv::Mat LabelMask(const Eigen::Isometry3d& X_LI, int width_px, int height_px,
                    double spacing_lateral_m, double spacing_axial_m) const;

  /// CGAL's checks of tree mesh i (closed, manifold, self-intersections, orientation, volume).
  MeshCheck CheckTreeMesh(int i) const;

 private:
  struct Impl;
  explicit Phantom(std::unique_ptr<Impl> impl);
  // Build and FromSurfaces: tree ti's surface from mesh_tree(ti, its field), then the query structures.
  static Phantom Assemble(const PhantomScene& scene, const MeshExtent& extent,
                          const std::function<TreeSurface(int, const TreeField&)>& mesh_tree);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bifurc
