// Tests of phantoms/phantom.h against closed forms: a straight round tube (volume, oblique
// section area, ray entry/exit, normals, distance), analytic layers and spheres, the label
// mask against the analytic circle and against CGAL's inside test, mesh bytes deterministic in
// one process and across processes, and the mesh extent (a cut scene) against the whole one.
#include "phantoms/phantom.h"

#include "phantoms/femoral_scene.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "phantoms/vessel_tree.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

constexpr double kR = 0.004;      // tube radius (m)
constexpr double kDepth = 0.02;   // axis depth below the skin
constexpr double kLen = 0.08;     // axis from y = 0 to y = kLen

PhantomScene TubeScene() {
  PhantomScene s;
  VesselTree t;
  t.name = "tube";
  Vessel v{1, "T", VesselKind::kArtery, "blood", 0, {}};
  for (int i = 0; i <= 8; ++i) v.nodes.push_back({{0, kLen * i / 8, -kDepth}, kR, kR});
  t.vessels.push_back(v);
  s.trees.push_back(t);
  s.layers = {{101, "skin", "skin", 0, 0.002},
              {102, "fat", "fat", 0.002, 0.01},
              {103, "muscle", "muscle", 0.01, std::numeric_limits<double>::infinity()}};
  s.bones.push_back({201, "ball", "bone", {0.03, 0.04, -0.04}, 0.01, 0});
  s.scan_y_min_m = 0;
  s.scan_y_max_m = kLen;
  return s;
}

MeshConfig FineMesh() {
  MeshConfig m;
  m.facet_distance_mm = 0.02;
  m.facet_size_mm = 1.0;
  return m;
}

const Phantom& Tube() {
  static const Phantom p = Phantom::Build(TubeScene(), FineMesh());
  return p;
}

TEST(Phantom, TubeMeshIsClosedAndHasTheCapsuleVolume) {
  const MeshCheck c = Tube().CheckTreeMesh(0);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_FALSE(c.self_intersecting);
  EXPECT_TRUE(c.outward);
  EXPECT_EQ(c.components, 1);
  const double expected = M_PI * kR * kR * kLen + 4.0 / 3.0 * M_PI * kR * kR * kR;
  EXPECT_NEAR(c.volume_m3, expected, 0.01 * expected);
  EXPECT_NEAR(MeshVolume(Tube().tree_mesh(0)), c.volume_m3, 1e-12);
}

// FromSurfaces over Build's surfaces is Build's phantom: given whole (normals and ids, what the
// anatomy cache stores) or as bare meshes (normals and ids from the field, as Build does).
TEST(Phantom, FromSurfacesOfABuildIsThatPhantom) {
  for (const bool bare : {false, true}) {
    TreeSurface t = Tube().tree_surface(0);
    if (bare) {
      t.vertex_normals.clear();
      t.face_vessel_ids.clear();
    }
    const Phantom p = Phantom::FromSurfaces(TubeScene(), MeshExtent{}, {t});
    const TreeSurface a = Tube().tree_surface(0), b = p.tree_surface(0);
    EXPECT_EQ(a.mesh.faces, b.mesh.faces) << bare;
    EXPECT_EQ(a.face_vessel_ids, b.face_vessel_ids) << bare;
    ASSERT_EQ(a.vertex_normals.size(), b.vertex_normals.size());
    EXPECT_EQ(std::memcmp(a.vertex_normals.data(), b.vertex_normals.data(), a.vertex_normals.size() * 24), 0) << bare;
    for (double x : {-0.004, -0.001, 0.0, 0.002}) {
      const auto ha = Tube().CastRay({x, 0.02, -0.035}, {0, 0, 1}, 0.05);
      const auto hb = p.CastRay({x, 0.02, -0.035}, {0, 0, 1}, 0.05);
      ASSERT_EQ(ha.size(), hb.size());
      for (size_t k = 0; k < ha.size(); ++k) {
        EXPECT_EQ(ha[k].distance_m, hb[k].distance_m);
        EXPECT_EQ(ha[k].normal_L, hb[k].normal_L);
      }
      EXPECT_EQ(Tube().SignedDistance({x, 0.01, -0.018}), p.SignedDistance({x, 0.01, -0.018}));
    }
  }
  TreeSurface wrong = Tube().tree_surface(0);
  wrong.vertex_normals.pop_back();
  EXPECT_THROW(Phantom::FromSurfaces(TubeScene(), MeshExtent{}, {wrong}), std::logic_error);
  wrong = Tube().tree_surface(0);
  wrong.mesh.faces[0][1] = static_cast<int>(wrong.mesh.vertices.size());
  EXPECT_THROW(Phantom::FromSurfaces(TubeScene(), MeshExtent{}, {wrong}), std::logic_error);
  EXPECT_THROW(Phantom::FromSurfaces(TubeScene(), MeshExtent{}, {}), std::logic_error);
}

// A set cancel flag stops the meshing (unwinding CGAL's mesher: the sanitizer build checks
// that nothing leaks); a clear one changes nothing.
TEST(Phantom, ACancelledBuildThrowsAndAClearFlagBuildsTheSamePhantom) {
  std::atomic<bool> cancel{true};
  EXPECT_THROW(Phantom::Build(TubeScene(), FineMesh(), MeshExtent{}, &cancel), PhantomBuildCancelled);
  cancel = false;
  const Phantom p = Phantom::Build(TubeScene(), FineMesh(), MeshExtent{}, &cancel);
  EXPECT_EQ(p.tree_mesh(0).faces, Tube().tree_mesh(0).faces);
}

TEST(Phantom, ObliqueCrossSectionHasTheEllipseArea) {
  for (double deg : {0.0, 30.0, 50.0}) {
    const double a = deg * M_PI / 180;
    const Eigen::Vector3d n(std::sin(a), std::cos(a), 0);
    const auto curves = Tube().CrossSection({0, 0.04, -kDepth}, n);
    ASSERT_EQ(curves.size(), 1u) << deg;
    const double expected = M_PI * kR * kR / std::cos(a);
    EXPECT_NEAR(curves[0].area_m2, expected, 0.01 * expected) << deg;
    EXPECT_EQ(curves[0].vessel_id, 1);
    for (const auto& p : curves[0].points_L) EXPECT_NEAR((p - Eigen::Vector3d(0, 0.04, -kDepth)).dot(n), 0, 1e-9);
  }
}

TEST(Phantom, RaysHitTheTubeAtTheAnalyticDistances) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 200; ++i) {
    // A ray perpendicular to the axis, at lateral offset b from it, starting 20 mm away.
    const double y = 0.01 + 0.06 * u(rng), phi = 2 * M_PI * u(rng), b = 0.9 * kR * (2 * u(rng) - 1);
    const Eigen::Vector3d radial(std::cos(phi), 0, std::sin(phi)), side(-std::sin(phi), 0, std::cos(phi));
    const Eigen::Vector3d origin = Eigen::Vector3d(0, y, -kDepth) + 0.02 * radial + b * side;
    const auto hits = Tube().CastRay(origin, -radial, 1.0, kRayVessels);
    ASSERT_EQ(hits.size(), 2u) << i;
    const double half = std::sqrt(kR * kR - b * b);
    EXPECT_NEAR(hits[0].distance_m, 0.02 - half, 5e-5);
    EXPECT_NEAR(hits[1].distance_m, 0.02 + half, 5e-5);
    EXPECT_TRUE(hits[0].entering);
    EXPECT_FALSE(hits[1].entering);
    EXPECT_EQ(hits[0].structure_id, 1);
    // Outward normals: the radial direction at the hit point (faceted: within a few degrees).
    for (const RayHit& h : hits) {
      Eigen::Vector3d expected = h.point_L - Eigen::Vector3d(0, h.point_L.y(), -kDepth);
      EXPECT_GT(h.normal_L.dot(expected.normalized()), 0.99);
      EXPECT_NEAR((h.point_L - (origin - radial * h.distance_m)).norm(), 0, 1e-12);
    }
  }
}

TEST(Phantom, RayThroughAMeshVertexIsReportedOnce) {
  const TriangleMesh& m = Tube().tree_mesh(0);
  int tested = 0;
  for (size_t i = 0; i < m.vertices.size() && tested < 50; i += 37) {
    const Eigen::Vector3d v = m.vertices[i];
    if (v.y() < 0.005 || v.y() > 0.075) continue;
    const Eigen::Vector3d out_dir = Eigen::Vector3d(v.x(), 0, v.z() + kDepth).normalized();
    const auto hits = Tube().CastRay(v + 0.01 * out_dir, -out_dir, 1.0, kRayVessels);
    EXPECT_EQ(hits.size(), 2u) << "vertex " << i;
    ++tested;
  }
  EXPECT_GT(tested, 10);
}

TEST(Phantom, LayerAndSphereHitsAreAnalytic) {
  // Straight down through the skin at x = 0.03 (misses the tube, crosses the ball).
  const auto hits = Tube().CastRay({0.03, 0.04, 0.01}, {0, 0, -1}, 0.1);
  ASSERT_EQ(hits.size(), 5u);
  const double expected[] = {0.01, 0.012, 0.02, 0.04, 0.06};
  const int ids[] = {101, 102, 103, 201, 201};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(hits[i].distance_m, expected[i], 1e-12) << i;
    EXPECT_EQ(hits[i].structure_id, ids[i]) << i;
  }
  EXPECT_TRUE(hits[3].entering);
  EXPECT_FALSE(hits[4].entering);
  EXPECT_NEAR(hits[3].normal_L.z(), 1, 1e-12);
  EXPECT_EQ(Tube().MaterialAt({0, 0.04, -kDepth}), "blood");
  EXPECT_EQ(Tube().MaterialAt({0.03, 0.04, -0.04}), "bone");
  EXPECT_EQ(Tube().MaterialAt({0.03, 0.04, -0.005}), "fat");
  EXPECT_EQ(Tube().MaterialAt({0.03, 0.04, 0.001}), "air");
  EXPECT_EQ(Tube().structure(102).kind, StructureKind::kLayer);
}

TEST(Phantom, InsideLabelAndDistance) {
  EXPECT_TRUE(Tube().Inside({0, 0.04, -kDepth}));
  EXPECT_FALSE(Tube().Inside({0, 0.04, -kDepth + 1.1 * kR}));
  EXPECT_EQ(Tube().LabelAt({0.001, 0.04, -kDepth}), 1);
  EXPECT_EQ(Tube().LabelAt({0.01, 0.04, -kDepth}), 0);
  EXPECT_NEAR(Tube().SignedDistance({0, 0.04, -kDepth}), -kR, 5e-5);
  EXPECT_NEAR(Tube().SignedDistance({0.01, 0.04, -kDepth}), 0.01 - kR, 5e-5);
}

// A transverse image plane at y: x_I = +x_L, y_I = -z_L (down), origin at the top-left pixel.
Eigen::Isometry3d TransversePlane(double y, double x0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  X.translation() << x0, y, 0;
  return X;
}

TEST(Phantom, LabelMaskMatchesTheCircleAndTheInsideTest) {
  const double sl = 0.1e-3, sa = 0.1e-3;
  const int w = 120, h = 300;
  const Eigen::Isometry3d X = TransversePlane(0.04, -0.006);
  const cv::Mat mask = Tube().LabelMask(X, w, h, sl, sa);
  ASSERT_EQ(mask.type(), CV_16UC1);
  ASSERT_EQ(mask.rows, h);
  ASSERT_EQ(mask.cols, w);
  int inside_count = 0, mismatches_inside_test = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d p = X * Eigen::Vector3d(u * sl, v * sa, 0);
      const int label = mask.at<uint16_t>(v, u);
      const double r = std::hypot(p.x(), p.z() + kDepth);
      // Analytic circle, except within the mesh tolerance of the wall.
      if (std::abs(r - kR) > 6e-5) {
        EXPECT_EQ(label, r < kR ? 1 : 0) << u << "," << v;
      }
      // Brute force: the phantom's inside test (the tree field's sign) per pixel centre, but
      // for the centres on the lumen surface to the crossings' tolerance (0.1 um: this tube's
      // integer points of the circle).
      if (label != Tube().LabelAt(p) && std::abs(r - kR) > 1e-7) ++mismatches_inside_test;
      inside_count += label == 1;
    }
  }
  EXPECT_EQ(mismatches_inside_test, 0);
  EXPECT_NEAR(inside_count * sl * sa, M_PI * kR * kR, 0.02 * M_PI * kR * kR);
}

TEST(Phantom, ImagedDiameterIsRightToATenthOfAMillimetre) {
  // Fine pixels across the tube centre row: width of the label run vs 2 r.
  const double s = 0.01e-3;
  const int w = 1000;
  for (double y : {0.02, 0.037, 0.061}) {
    const Eigen::Isometry3d X = TransversePlane(y, -0.005);
    const cv::Mat mask = Tube().LabelMask(X, w, 2001, s, s);
    int run = 0;
    for (int u = 0; u < w; ++u) run += mask.at<uint16_t>(2000, u) == 1;  // v = 20 mm: the axis
    EXPECT_NEAR(run * s, 2 * kR, 0.1e-3) << y;
  }
}

// The issue asks the *default* resolution to image diameters right to 0.1 mm: same check on a
// tube meshed with the default MeshConfig, at many positions along it.
TEST(Phantom, DefaultResolutionImagesDiametersToATenthOfAMillimetre) {
  const Phantom p = Phantom::Build(TubeScene(), MeshConfig{});
  const double s = 0.01e-3;
  const int w = 1000;
  for (double y = 0.012; y < 0.07; y += 0.0043) {
    const cv::Mat mask = p.LabelMask(TransversePlane(y, -0.005), w, 2001, s, s);
    int run = 0;
    for (int u = 0; u < w; ++u) run += mask.at<uint16_t>(2000, u) == 1;
    EXPECT_NEAR(run * s, 2 * kR, 0.1e-3) << y;
  }
}

// Mesh bytes are deterministic within one process and across processes (internal/mesher.h):
// the default phantom built, then a different phantom, then the default again in this process
// (the heap now laid out differently, the trees meshed on parallel threads when two processors
// are usable), and once in a fresh child process restricted to one processor (the trees then
// meshed one after the other) give the same STL and PLY bytes.
constexpr char kChildOut[] = "BIFURC_PHANTOM_TEST_CHILD_OUT";

std::string MeshBytes(const Phantom& p) {
  std::string bytes;
  for (int i = 0; i < p.num_trees(); ++i)
    bytes += BinaryStl(p.tree_mesh(i), "t", 1e3) + BinaryPly(p.tree_mesh(i), "t", 1e3);
  return bytes;
}

Phantom DefaultPhantom(uint64_t seed) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  return Phantom::Build(MakeFemoralScene(c, seed).scene, c.mesh);
}

// The child of the test below: when the environment names an output file, this binary builds
// the default phantom on one processor, writes its mesh bytes there and exits before any test
// runs (a static initialiser, so the child is never a test case of its own).
[[maybe_unused]] const bool kRunAsChild = [] {
  const char* out = std::getenv(kChildOut);
  if (out == nullptr) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(sched_getcpu(), &one);
  if (sched_setaffinity(0, sizeof(one), &one) != 0) std::_Exit(3);
  std::ofstream(out, std::ios::binary) << MeshBytes(DefaultPhantom(1));
  std::_Exit(0);
}();

TEST(PhantomDeterminism, SameMeshBytesInOneProcessAndAcrossProcesses) {
  const std::string first = MeshBytes(DefaultPhantom(1));
  ASSERT_GT(first.size(), 100000u);
  const std::string other = MeshBytes(DefaultPhantom(2));
  EXPECT_NE(other, first);
  EXPECT_TRUE(MeshBytes(DefaultPhantom(1)) == first) << "second build in this process differs";

  const std::string path = (std::filesystem::temp_directory_path() /
                            ("bifurc_phantom_child_" + std::to_string(::getpid()))).string();
  // system() runs a shell, whose /proc/self/exe is the shell: resolve this binary first.
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  ASSERT_EQ(std::system((std::string(kChildOut) + "=" + path + " " + self + " > /dev/null")
                            .c_str()),
            0);
  std::ifstream in(path, std::ios::binary);
  const std::string child(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(path);
  EXPECT_TRUE(child == first) << "the child process's build differs (" << child.size() << " vs "
                              << first.size() << " bytes)";
}

// A mesh extent cuts the trees outside the range but leaves the surface inside it: the tube
// cut to y in [30, 50] mm still images its diameter right to 0.1 mm there, is closed and
// outward, and ends within the cut margin plus a radius of the range.
TEST(Phantom, MeshExtentKeepsTheSurfaceInsideTheRange) {
  const MeshExtent extent{0.03, 0.05};
  const Phantom p = Phantom::Build(TubeScene(), MeshConfig{}, extent);
  EXPECT_EQ(p.mesh_extent().y_min_m, 0.03);
  const MeshCheck c = p.CheckTreeMesh(0);
  EXPECT_TRUE(c.closed && c.manifold && c.outward && !c.self_intersecting);
  EXPECT_EQ(c.components, 1);
  const double margin = TreeField(TubeScene().trees[0]).cut_margin_m();
  for (const auto& v : p.tree_mesh(0).vertices) {
    // Beyond the cut's rounded caps by at most the enclosing offset (internal/mesher.h).
    const double offset = 1.25 * MeshConfig{}.facet_distance_mm * 1e-3 + 1e-4;
    EXPECT_GT(v.y(), extent.y_min_m - margin - kR - offset);
    EXPECT_LT(v.y(), extent.y_max_m + margin + kR + offset);
  }
  const double s = 0.01e-3;
  for (double y = 0.0301; y < 0.05; y += 0.0023) {
    const cv::Mat mask = p.LabelMask(TransversePlane(y, -0.005), 1000, 2001, s, s);
    int run = 0;
    for (int u = 0; u < 1000; ++u) run += mask.at<uint16_t>(2000, u) == 1;
    EXPECT_NEAR(run * s, 2 * kR, 0.1e-3) << y;
  }
}

// The same on the default femoral scene, against the whole-scene build: inside the extent every
// vessel's imaged area agrees to 2 % and its centroid to 0.1 mm.
TEST(Phantom, MeshExtentAgreesWithTheWholeSceneInsideTheRange) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  const PhantomScene scene = MakeFemoralScene(c, 1).scene;
  const Phantom whole = Phantom::Build(scene, c.mesh);
  const MeshExtent extent{0.0, 0.06};
  const Phantom cut = Phantom::Build(scene, c.mesh, extent);
  int compared = 0;
  for (const double y : {0.0, 0.013, 0.031, 0.047, 0.06}) {
    const double px = 0.1e-3;
    const cv::Mat a = whole.LabelMask(TransversePlane(y, -0.025), 500, 500, px, px);
    const cv::Mat b = cut.LabelMask(TransversePlane(y, -0.025), 500, 500, px, px);
    for (int id = 1; id <= 6; ++id) {
      const cv::Mat ma = a == id, mb = b == id;
      const int na = cv::countNonZero(ma), nb = cv::countNonZero(mb);
      if (na == 0 && nb == 0) continue;
      ASSERT_GT(na, 100) << "y " << y << " id " << id;
      EXPECT_NEAR(nb, na, 0.02 * na) << "y " << y << " id " << id;
      const cv::Moments mo_a = cv::moments(ma, true), mo_b = cv::moments(mb, true);
      EXPECT_NEAR(mo_b.m10 / mo_b.m00 * px, mo_a.m10 / mo_a.m00 * px, 0.1e-3) << y << " " << id;
      EXPECT_NEAR(mo_b.m01 / mo_b.m00 * px, mo_a.m01 / mo_a.m00 * px, 0.1e-3) << y << " " << id;
      ++compared;
    }
  }
  EXPECT_GE(compared, 10);
  // Less is meshed.
  EXPECT_LT(cut.tree_mesh(0).vertices.size(), whole.tree_mesh(0).vertices.size());
}

// The slice index (Phantom::PrepareSlice) is a speed hint only: on the default human and pig
// phantoms, in transverse planes along the whole scan and tilted about every axis, the label
// masks and every scanline's hits (finite and infinite rays, all targets) are the same, field
// for field, with the index and without it; a ray outside the prepared plane is unaffected.
// The same crossings: the mesh candidates agree exactly; the slice index casts each line of its
// plane once from above the vessels (Phantom::PrepareSlice), so the crossings projected onto
// the lumen surface from there agree with a ray's own to the projection's tolerance (0.1 um)
// and its normals to rounding. `exact`: bit for bit (two queries by the same path).
void ExpectSameHits(const std::vector<RayHit>& a, const std::vector<RayHit>& b, const std::string& where,
                    bool exact = false) {
  ASSERT_EQ(a.size(), b.size()) << where;
  const double t_tol = exact ? 0 : 2e-7, n_tol = exact ? 0 : 1e-9;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k].distance_m, b[k].distance_m, t_tol) << where << " hit " << k;
    EXPECT_LE((a[k].point_L - b[k].point_L).norm(), t_tol) << where << " hit " << k;
    EXPECT_LE((a[k].normal_L - b[k].normal_L).norm(), n_tol) << where << " hit " << k;
    EXPECT_EQ(a[k].structure_id, b[k].structure_id) << where << " hit " << k;
    EXPECT_EQ(a[k].tree, b[k].tree) << where << " hit " << k;
    EXPECT_EQ(a[k].entering, b[k].entering) << where << " hit " << k;
  }
}

TEST(Phantom, SliceIndexGivesTheSameHitsAndMasks) {
  struct Frame {
    cv::Mat mask;
    std::vector<std::vector<RayHit>> lines;
  };
  const int w = 256, h = 256;
  const double px = 0.2e-3;
  int planes = 0, hits_seen = 0;
  for (const PhantomPreset preset : {PhantomPreset::kHuman, PhantomPreset::kPig}) {
    const PhantomConfig c = PresetPhantomConfig(preset);
    const PhantomScene scene = MakeFemoralScene(c, 3).scene;
    const Phantom p = Phantom::Build(scene, c.mesh);
    auto render = [&](const Eigen::Isometry3d& X) {
      Frame f;
      p.PrepareSlice(X);
      f.mask = p.LabelMask(X, w, h, px, px);
      const Eigen::Vector3d d = X.linear().col(1);
      for (int i = 0; i < w; ++i) {
        const Eigen::Vector3d o = X * Eigen::Vector3d((i + 0.5) * px, -0.5 * px, 0);
        f.lines.push_back(p.CastRay(o, d, h * px, kRayAll));
        f.lines.push_back(p.CastRay(o, d, std::numeric_limits<double>::infinity(), kRayVessels));
      }
      return f;
    };
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-0.35, 0.35);
    for (int k = 0; k < 12; ++k) {
      const double y = scene.scan_y_min_m + (k + 0.5) / 12 * (scene.scan_y_max_m - scene.scan_y_min_m);
      Eigen::Isometry3d X = TransversePlane(y, -0.5 * w * px);
      X.translation().z() = -0.002;
      if (k % 3 != 0) {
        const Eigen::Vector3d centre = X * Eigen::Vector3d(0.5 * w * px, 0.3 * h * px, 0);
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
        X = Eigen::Translation3d(centre) * Eigen::Isometry3d(R) * Eigen::Translation3d(-centre) * X;
      }
      Phantom::UseSliceIndex(false);
      const Frame ref = render(X);
      Phantom::UseSliceIndex(true);
      const Frame got = render(X);
      const std::string where = std::string(preset == PhantomPreset::kHuman ? "human" : "pig") + " plane " +
                                std::to_string(k);
      EXPECT_EQ(cv::countNonZero(ref.mask != got.mask), 0) << where;
      ASSERT_EQ(ref.lines.size(), got.lines.size());
      for (size_t i = 0; i < ref.lines.size(); ++i) {
        ExpectSameHits(ref.lines[i], got.lines[i], where + " line " + std::to_string(i));
        hits_seen += static_cast<int>(ref.lines[i].size());
      }
      // A ray out of the plane (tilted 1e-3 rad out of it) after PrepareSlice: as without it.
      const Eigen::Vector3d o = X * Eigen::Vector3d(0.5 * w * px, 0, 0);
      const Eigen::Vector3d d = (X.linear() * Eigen::Vector3d(0, 1, 1e-3)).normalized();
      Phantom::UseSliceIndex(false);
      const auto off_ref = p.CastRay(o, d, 0.1, kRayVessels);
      Phantom::UseSliceIndex(true);
      p.PrepareSlice(X);
      ExpectSameHits(off_ref, p.CastRay(o, d, 0.1, kRayVessels), where + " off-plane ray", true);
      ++planes;
    }
  }
  EXPECT_EQ(planes, 24);
  EXPECT_GT(hits_seen, 5000);
}

// The imaged lumen contours against the implicit surface (issue 45: a mesh may be coarser
// where nothing is imaged as long as the imaged contours stay within 0.05 mm of the field).
// The label mask's contour along each of its columns is where the column's ray crosses a
// vessel mesh (LabelMask switches labels there): at every such crossing in the image the
// field's first-order distance |f| / |grad f| must be <= 0.05 mm, and every column must
// cross a tree's mesh exactly when it passes through that tree's lumen by more than 0.05 mm
// (the field's minimum along the column, sampled every 0.1 mm, < -0.05 mm: crossed; > +0.05
// mm: not crossed), so that no lumen is missed or added at its lateral silhouette either.
struct ContourStats {
  double max_distance_m = 0;
  int crossings = 0, far = 0, missed = 0, extra = 0, columns = 0;
};

ContourStats ImagedContours(const Phantom& p, int width_px, double width_m, double depth_m, double step_y_m) {
  ContourStats s;
  std::vector<TreeField> fields;
  for (const VesselTree& t : p.scene().trees) fields.emplace_back(t);
  auto distance = [&](int tree, const Eigen::Vector3d& q) {
    const TreeField& f = fields[tree];
    Eigen::Vector3d g;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = 1e-7;
      g[k] = (f(q + e) - f(q - e)) / 2e-7;
    }
    return f(q) / g.norm();
  };
  const double px = width_m / width_px;
  const Eigen::Vector3d d(0, 0, -1);
  for (double y = p.scene().scan_y_min_m; y <= p.scene().scan_y_max_m; y += step_y_m) {
    const Eigen::Isometry3d X = TransversePlane(y, -0.5 * (width_px - 1) * px);
    p.PrepareSlice(X);
    for (int u = 0; u < width_px; ++u) {
      const Eigen::Vector3d o = X * Eigen::Vector3d(u * px, 0, 0);
      const std::vector<RayHit> hits = p.CastRay(o, d, depth_m, kRayVessels);
      ++s.columns;
      for (const RayHit& h : hits) {
        const double dist = std::abs(distance(h.tree, h.point_L));
        s.max_distance_m = std::max(s.max_distance_m, dist);
        ++s.crossings;
        if (dist > 0.05e-3) ++s.far;
      }
      for (int ti = 0; ti < p.num_trees(); ++ti) {
        const Eigen::Vector3d lo = fields[ti].box_min(), hi = fields[ti].box_max();
        if (o.x() < lo.x() - 1e-3 || o.x() > hi.x() + 1e-3) continue;
        // The tree's lumen intervals on the column by the mesh: (entry, exit) pairs.
        std::vector<std::pair<double, double>> runs;
        double open = -1;
        for (const RayHit& h : hits) {
          if (h.tree != ti) continue;
          if (h.entering) {
            open = h.distance_m;
          } else {
            runs.push_back({std::max(open, 0.0), h.distance_m});
            open = -1;
          }
        }
        if (open >= 0) runs.push_back({open, depth_m});
        // The field sampled every 0.1 mm: every sample more than 0.05 mm inside lies in a run,
        // and every run holds a sample less than 0.05 mm outside.
        std::vector<bool> near(runs.size(), false);
        for (double t = std::max(0.0, -hi.z() - 1e-3); t <= std::min(depth_m, -lo.z() + 1e-3); t += 0.1e-3) {
          const double f = fields[ti](o + t * d);
          bool in_run = false;
          for (size_t r = 0; r < runs.size(); ++r)
            if (t >= runs[r].first && t <= runs[r].second) {
              in_run = true;
              if (f < 0.05e-3) near[r] = true;
            }
          if (f < -0.05e-3 && !in_run) ++s.missed;
        }
        for (size_t r = 0; r < runs.size(); ++r)
          if (!near[r] && runs[r].second - runs[r].first > 0.1e-3) ++s.extra;
      }
    }
  }
  return s;
}

TEST(Phantom, ImagedLumenContoursStayWithinFiftyMicrometresOfTheField) {
  for (const PhantomPreset preset : {PhantomPreset::kHuman, PhantomPreset::kPig, PhantomPreset::kPhantom})
    for (uint64_t seed : {1, 2, 3}) {
      const PhantomConfig c = PresetPhantomConfig(preset);
      const Phantom p = Phantom::Build(MakeFemoralScene(c, seed).scene, c.mesh);
      const ContourStats s = ImagedContours(p, 256, 0.038, 0.05, testing_size::Size(2.5e-3, 10e-3));
      std::cout << "measured imaged contours, " << EnumName(preset) << " seed " << seed << ": " << s.crossings
                << " crossings, largest distance " << s.max_distance_m * 1e3 << " mm, " << s.far
                << " beyond 0.05 mm; " << s.missed << " lumen samples outside, " << s.extra << " runs outside the lumen, "
                << s.columns << " columns\n";
      EXPECT_LE(s.max_distance_m, 0.05e-3);
      EXPECT_EQ(s.missed, 0);
      EXPECT_EQ(s.extra, 0);
    }
}

}  // namespace
}  // namespace bifurc
