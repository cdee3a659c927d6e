/// @file
/// bifurc.phantom (docs/python.md): the scenario's anatomy as `bifurc phantom` builds it
/// (tools/cli/cmd_phantom.cc): every vessel tree's mesh over the y_L range the scan images, in
/// millimetres in frame L, and ground_truth.json's document (tools/runner/anatomy_truth.h).

#include <memory>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "tools/runner/anatomy_cache.h"
#include "tools/runner/anatomy_truth.h"
#include "tools/python/binding.h"

namespace bifurc::python {

namespace {

// What the worker builds, before anything becomes a Python object.
struct BuiltPhantom {
  DrawnScene drawn;
  std::unique_ptr<const Phantom> phantom;
  GroundTruth truth_L;
  MeshExtent extent;
};

BuiltPhantom Build(const Scenario& s, const std::atomic<bool>* cancel) {
  // As the command: from the anatomy cache when it holds it (tools/runner/anatomy_cache.h);
  // a KeyboardInterrupt stops the meshing (the caller raises it).
  MeshedAnatomy a = LoadOrBuildAnatomy(s, AnatomyCacheSettings::FromEnvironment(), cancel);
  BuiltPhantom b;
  b.drawn = std::move(a.drawn);
  b.truth_L = std::move(a.truth_L);
  b.extent = a.extent;
  b.phantom = std::move(a.phantom);
  return b;
}

}  // namespace

void BindPhantom(py::module_& m) {
  m.def(
      "phantom",
      [](const PyScenario& s, py::object progress) {
        BuiltPhantom b = RunJob(progress, [&](Job& job) { return Build(s.value, &job.cancel); });
        const Phantom& phantom = *b.phantom;
        nlohmann::json truth = PhantomGroundTruthJson(s.value, b.drawn, phantom, b.truth_L, b.extent);
        py::list meshes;
        for (int i = 0; i < phantom.num_trees(); ++i) {
          const TriangleMesh& mesh = phantom.tree_mesh(i);
          const MeshCheck c = phantom.CheckTreeMesh(i);
          py::array_t<double> vertices({static_cast<py::ssize_t>(mesh.vertices.size()), py::ssize_t(3)});
          double* v = vertices.mutable_data();
          for (size_t k = 0; k < mesh.vertices.size(); ++k)
            for (int d = 0; d < 3; ++d) v[3 * k + d] = mesh.vertices[k][d] * 1e3;
          py::array_t<int32_t> faces({static_cast<py::ssize_t>(mesh.faces.size()), py::ssize_t(3)});
          int32_t* f = faces.mutable_data();
          for (size_t k = 0; k < mesh.faces.size(); ++k)
            for (int d = 0; d < 3; ++d) f[3 * k + d] = mesh.faces[k][d];
          py::dict d;
          d["tree"] = b.drawn.scene.trees[i].name;
          d["vertices_mm"] = vertices;
          d["faces"] = faces;
          d["face_vessel_ids"] = ArrayOf(phantom.face_vessel_ids(i));
          d["closed"] = c.closed;
          d["manifold"] = c.manifold;
          d["self_intersecting"] = c.self_intersecting;
          d["components"] = c.components;
          d["volume_mm3"] = c.volume_m3 * 1e9;
          meshes.append(d);
          truth["meshes"].push_back(MeshSummaryJson(phantom, b.drawn, i));
        }
        py::dict out;
        out["meshes"] = meshes;
        out["ground_truth"] = JsonToPython(truth);
        out["parameters_yaml"] = EmitYaml(YamlWriter::Write(b.drawn.parameters)) + "\n";
        return out;
      },
      py::arg("scenario"), py::arg("progress") = py::none());
}

}  // namespace bifurc::python
