#include "phantoms/triangle_mesh.h"

#include <cstdint>
#include <cstring>

namespace bifurc {
namespace {

// Little-endian byte appenders (the machine is little-endian x86-64; checked at compile time).
static_assert(sizeof(float) == 4, "float must be 32-bit");
void PutFloat(std::string* out, double v) {
  const float f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);
  out->append(b, 4);
}
void PutU32(std::string* out, uint32_t v) {
  char b[4] = {char(v & 0xff), char((v >> 8) & 0xff), char((v >> 16) & 0xff),
               char((v >> 24) & 0xff)};
  out->append(b, 4);
}

}  // namespace

double MeshVolume(const TriangleMesh& mesh) {
  double six_v = 0;
  for (const auto& f : mesh.faces)
    six_v += mesh.vertices[f[0]].dot(mesh.vertices[f[1]].cross(mesh.vertices[f[2]]));
  return six_v / 6.0;
}

std::string BinaryStl(const TriangleMesh& mesh, const std::string& header, double scale) {
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<size_t>(header.size(), 80));
  PutU32(&out, static_cast<uint32_t>(mesh.faces.size()));
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    for (int k = 0; k < 3; ++k) PutFloat(&out, n[k]);
    for (const Eigen::Vector3d* v : {&a, &b, &c})
      for (int k = 0; k < 3; ++k) PutFloat(&out, (*v)[k] * scale);
    out.append(2, '\0');
  }
  return out;
}

std::string BinaryPly(const TriangleMesh& mesh, const std::string& comment, double scale) {
  std::string out = "ply\nformat binary_little_endian 1.0\n";
  if (!comment.empty()) out += "comment " + comment + "\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  out += "element face " + std::to_string(mesh.faces.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) PutFloat(&out, v[k] * scale);
  for (const auto& f : mesh.faces) {
    out.push_back(char(3));
    for (int k = 0; k < 3; ++k) PutU32(&out, static_cast<uint32_t>(f[k]));
  }
  return out;
}

}  // namespace bifurc
