// Tests of phantoms/triangle_mesh.h against closed forms (a unit cube, a tetrahedron).
#include "phantoms/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cstring>

namespace bifurc {
namespace {

TriangleMesh Tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // outward
  return m;
}

TEST(TriangleMesh, TetrahedronVolumeIsOneSixth) {
  EXPECT_NEAR(MeshVolume(Tetrahedron()), 1.0 / 6.0, 1e-15);
  TriangleMesh m = Tetrahedron();
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  EXPECT_NEAR(MeshVolume(m), -1.0 / 6.0, 1e-15);
}

TEST(TriangleMesh, BinaryStlLayout) {
  const std::string stl = BinaryStl(Tetrahedron(), "hdr", 1000);
  ASSERT_EQ(stl.size(), 80u + 4u + 4u * 50u);
  EXPECT_EQ(stl.substr(0, 3), "hdr");
  uint32_t n = 0;
  std::memcpy(&n, stl.data() + 80, 4);
  EXPECT_EQ(n, 4u);
  // Face 3 (1,2,3): its normal is (1,1,1)/sqrt(3); its first vertex (1,0,0) m = (1000,0,0) mm.
  float v[12];
  std::memcpy(v, stl.data() + 84 + 3 * 50, 48);
  EXPECT_NEAR(v[0], 1 / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(v[3], 1000, 1e-3);
  EXPECT_NEAR(v[4], 0, 1e-6);
}

TEST(TriangleMesh, BinaryPlyHeaderAndSize) {
  const std::string ply = BinaryPly(Tetrahedron(), "test", 1);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment test\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\nproperty list uchar int "
      "vertex_indices\nend_header\n";
  ASSERT_EQ(ply.substr(0, header.size()), header);
  EXPECT_EQ(ply.size(), header.size() + 4 * 12 + 4 * 13);
}

}  // namespace
}  // namespace bifurc
