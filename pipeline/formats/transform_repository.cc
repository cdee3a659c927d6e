#include "pipeline/formats/transform_repository.h"

#include <Eigen/LU>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <queue>
#include <sstream>

#include "pipeline/core/check.h"

namespace bifurc::formats {

std::optional<TransformName> SplitTransformName(const std::string& name) {
  std::optional<TransformName> out;
  for (size_t i = 1; i + 2 < name.size(); ++i) {
    if (name.compare(i, 2, "To") != 0 || !std::isupper(static_cast<unsigned char>(name[i + 2]))) continue;
    if (out) return std::nullopt;  // a second split point: ambiguous
    out = TransformName{name.substr(0, i), name.substr(i + 2)};
  }
  if (out && !std::isupper(static_cast<unsigned char>(out->from[0]))) return std::nullopt;
  return out;
}

Eigen::Matrix4d ParseMatrixText(const std::string& text, const std::string& where) {
  std::istringstream is(text);
  std::vector<double> v;
  std::string tok;
  while (is >> tok) {
    char* end = nullptr;
    const double d = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size() || !std::isfinite(d))
      throw InputError(where + ": must be 16 finite numbers (got " + Printable(text) + ")");
    v.push_back(d);
    if (v.size() > 16) break;
  }
  if (v.size() != 16)
    throw InputError(where + ": must be 16 finite numbers, a 4x4 matrix row by row (got " + Printable(text) + ")");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
  if (std::abs(m(3, 0)) > 1e-9 || std::abs(m(3, 1)) > 1e-9 || std::abs(m(3, 2)) > 1e-9 || std::abs(m(3, 3) - 1) > 1e-9)
    throw InputError(where + ": last row must be 0 0 0 1 (got " + Printable(text) + ")");
  m.row(3) << 0, 0, 0, 1;
  return m;
}

void TransformRepository::Set(const TransformName& name, const Eigen::Matrix4d& matrix_mm, bool ok,
                              const std::string& source) {
  for (Edge& e : edges_)
    if ((e.name.from == name.from && e.name.to == name.to) || (e.name.from == name.to && e.name.to == name.from)) {
      e = Edge{name, matrix_mm, ok, source};
      return;
    }
  edges_.push_back(Edge{name, matrix_mm, ok, source});
}

std::vector<std::string> TransformRepository::Names() const {
  std::vector<std::string> names;
  for (const Edge& e : edges_) names.push_back(e.name.Name());
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<TransformRepository::Found> TransformRepository::Get(const TransformName& name) const {
  Found found;
  if (name.from == name.to) {
    found.path = "identity";
    return found;
  }
  // Breadth-first over the frames, neighbours in the order of the transforms' names.
  std::vector<const Edge*> sorted;
  for (const Edge& e : edges_) sorted.push_back(&e);
  std::sort(sorted.begin(), sorted.end(), [](const Edge* a, const Edge* b) { return a->name.Name() < b->name.Name(); });
  struct Step {
    const Edge* edge;
    bool forward;  // traversed FROM -> TO as stored
    std::string previous;
  };
  std::map<std::string, Step> reached;
  reached[name.from] = {nullptr, true, ""};
  std::queue<std::string> queue;
  queue.push(name.from);
  while (!queue.empty() && !reached.count(name.to)) {
    const std::string at = queue.front();
    queue.pop();
    for (const Edge* e : sorted) {
      const bool forward = e->name.from == at;
      if (!forward && e->name.to != at) continue;
      // An affine transform without an inverse cannot be walked backwards.
      if (!forward && std::abs(e->matrix_mm.topLeftCorner<3, 3>().determinant()) < 1e-15) continue;
      const std::string next = forward ? e->name.to : e->name.from;
      if (reached.count(next)) continue;
      reached[next] = {e, forward, at};
      queue.push(next);
    }
  }
  if (!reached.count(name.to)) return std::nullopt;
  // The product along the path, from the last factor back to the first.
  std::vector<const Step*> steps;
  for (std::string f = name.to; f != name.from; f = reached.at(f).previous) steps.push_back(&reached.at(f));
  found.matrix_mm = Eigen::Matrix4d::Identity();
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    const Step& s = **it;
    Eigen::Matrix4d m = s.forward ? s.edge->matrix_mm : Eigen::Matrix4d(s.edge->matrix_mm.inverse());
    m.row(3) << 0, 0, 0, 1;
    found.matrix_mm = m * found.matrix_mm;
    if (!s.edge->ok && found.ok) {
      found.ok = false;
      found.invalid = s.edge->name.Name();
    }
  }
  if (steps.size() == 1 && steps[0]->forward) found.source = steps[0]->edge->source;
  for (const Step* s : steps) {
    const std::string factor = s->forward ? s->edge->name.Name() : "inverse(" + s->edge->name.Name() + ")";
    found.path += (found.path.empty() ? "" : " * ") + factor;
  }
  return found;
}

}  // namespace bifurc::formats
