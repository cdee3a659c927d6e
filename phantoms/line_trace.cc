#include "phantoms/line_trace.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/check.h"

namespace bifurc {

std::vector<LineCrossing> TraceLine(const PhantomScene& scene, const std::vector<TreeField>& fields,
                                    const Eigen::Vector3d& o, const Eigen::Vector3d& d, double length_m,
                                    double radius_m, double step_m) {
  BIFURC_CHECK(fields.size() == scene.trees.size() && step_m > 0);
  std::vector<LineCrossing> out;
  auto at = [&](double s) -> Eigen::Vector3d { return o + s * d; };
  for (size_t t = 0; t < fields.size(); ++t) {
    const TreeField& f = fields[t];
    // March: sign changes are boundaries; a local minimum of the value outside, below the
    // radius, is a graze.
    double prev_s = 0, prev_v = f(at(0));
    double min_v = prev_v, min_s = 0;  // closest approach while outside
    bool outside_run = prev_v >= 0;
    bool entered_run = false;
    const int n = static_cast<int>(std::ceil(length_m / step_m));
    for (int i = 1; i <= n; ++i) {
      const double s = std::min(length_m, i * step_m);
      const double v = f(at(s));
      if ((v < 0) != (prev_v < 0)) {
        double lo = prev_s, hi = s;
        const bool inside_lo = prev_v < 0;
        for (int k = 0; k < 60 && hi - lo > 1e-7; ++k) {
          const double mid = 0.5 * (lo + hi);
          ((f(at(mid)) < 0) == inside_lo ? lo : hi) = mid;
        }
        LineCrossing c;
        c.s_m = 0.5 * (lo + hi);
        c.p_L = at(c.s_m);
        c.tree = static_cast<int>(t);
        c.entering = !inside_lo;
        // The vessel of the lumen there: just inside it.
        c.structure_id = f.NearestVesselId(at(c.entering ? hi : lo));
        out.push_back(c);
        if (c.entering) entered_run = true;
        outside_run = !c.entering;
        min_v = outside_run ? v : min_v;
        min_s = s;
      } else if (v >= 0 && v < min_v) {
        min_v = v;
        min_s = s;
      }
      prev_s = s;
      prev_v = v;
    }
    // A lumen the line never enters but passes within the radius of.
    if (!entered_run && min_v < radius_m) {
      LineCrossing c;
      c.s_m = min_s;
      c.p_L = at(min_s);
      c.tree = static_cast<int>(t);
      c.graze = true;
      c.clearance_m = min_v;
      c.structure_id = f.NearestVesselId(c.p_L);
      out.push_back(c);
    }
  }
  // Bones: spheres in closed form.
  for (const SphereStructure& b : scene.bones) {
    const Eigen::Vector3d oc = o - b.centre_L;
    const double bq = oc.dot(d), cq = oc.squaredNorm() - b.radius_m * b.radius_m;
    const double disc = bq * bq - cq;
    if (disc <= 0) continue;
    for (int sign : {-1, 1}) {
      const double s = -bq + sign * std::sqrt(disc);
      if (s <= 0 || s > length_m) continue;
      LineCrossing c;
      c.s_m = s;
      c.p_L = at(s);
      c.structure_id = b.id;
      c.entering = sign < 0;
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(), [](const LineCrossing& a, const LineCrossing& b) { return a.s_m < b.s_m; });
  return out;
}

}  // namespace bifurc
