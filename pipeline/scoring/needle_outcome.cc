#include "pipeline/scoring/needle_outcome.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifurc {

double ArcOfNearest(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p, double* distance_m) {
  double best = std::numeric_limits<double>::infinity(), best_arc = 0, arc = 0;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d ab = points[i + 1] - points[i];
    const double len = ab.norm();
    const double t = len > 0 ? std::clamp((p - points[i]).dot(ab) / (len * len), 0.0, 1.0) : 0.0;
    const double d = (points[i] + t * ab - p).norm();
    if (d < best) best = d, best_arc = arc + t * len;
    arc += len;
  }
  if (points.size() == 1) best = (points[0] - p).norm();
  if (distance_m) *distance_m = best;
  return best_arc;
}

namespace {

// A lumen along the needle: from the crossing where the axis enters it to the next where it
// leaves the same tree (the anatomy's far side, when it does not leave: infinity).
struct Lumen {
  double s_in = 0, s_out = std::numeric_limits<double>::infinity();
  Eigen::Vector3d p_in = Eigen::Vector3d::Zero();
  std::string vessel;
  bool artery = false;
};

std::vector<Lumen> LumensAlong(const std::vector<NeedleCrossing>& crossings) {
  std::vector<Lumen> out;
  for (size_t i = 0; i < crossings.size(); ++i) {
    const NeedleCrossing& c = crossings[i];
    if (c.kind != NeedleCrossing::Kind::kLumen || c.graze || !c.entering) continue;
    Lumen l;
    l.s_in = c.s_m;
    l.p_in = c.p_W;
    l.vessel = c.vessel;
    l.artery = c.artery;
    for (size_t j = i + 1; j < crossings.size(); ++j)
      if (crossings[j].kind == NeedleCrossing::Kind::kLumen && !crossings[j].graze && !crossings[j].entering &&
          crossings[j].tree == c.tree) {
        l.s_out = crossings[j].s_m;
        break;
      }
    out.push_back(l);
  }
  return out;
}

// Signed distance along the parent artery from the carina to `p` on artery `vessel` (m): positive
// cranial; negative into a branch. NaN for another artery.
double ToCarina(const NeedleTruth& t, const std::string& vessel, const Eigen::Vector3d& p) {
  if (vessel == t.parent.vessel) return t.carina_arc_m - ArcOfNearest(t.parent.points_W, p);
  for (const NeedleCentreline& b : t.branches)
    if (vessel == b.vessel) return -(ArcOfNearest(b.points_W, p) - ArcOfNearest(b.points_W, t.carina_W));
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

NeedleOutcome ClassifyNeedle(const Eigen::Vector3d& entry_W, const Eigen::Vector3d& direction_W, double advance_m,
                             const std::vector<NeedleCrossing>& crossings, const NeedleTruth& truth,
                             const NeedleTenting& tenting) {
  NeedleOutcome o;
  o.cranial_limit = truth.cranial_limit;
  o.cranial_limit_m = truth.cranial_limit_m;
  o.sent = true;
  o.entry_W = entry_W;
  o.direction_W = direction_W.normalized();
  // The tip: the executed advance, or the first bone surface before it.
  double tip = std::max(0.0, advance_m);
  for (const NeedleCrossing& c : crossings)
    if (c.kind == NeedleCrossing::Kind::kBone && c.entering && c.s_m < tip) {
      tip = c.s_m;
      o.hit_bone = true;
      break;
    }
  o.advance_m = tip;
  o.tip_W = entry_W + tip * o.direction_W;
  o.puncture_to_carina_m = std::numeric_limits<double>::quiet_NaN();
  o.puncture_to_cranial_limit_m = std::numeric_limits<double>::quiet_NaN();
  // Walls the tip reaches, in order: each is punctured once the tip is its tenting depth past it.
  double puncture_s_first = std::numeric_limits<double>::infinity();
  for (const Lumen& l : LumensAlong(crossings)) {
    if (l.s_in >= tip) break;
    const double puncture_s = l.s_in + (l.artery ? tenting.artery_m : tenting.vein_m);
    if (tip < puncture_s) break;  // the tip stopped on the tented wall
    o.lumens_entered.push_back(l.vessel);
    if (!l.artery) {
      o.vein_crossed = true;
      if (!o.artery_punctured) o.other_vessel_crossed = true;
      continue;
    }
    if (o.artery_punctured) continue;  // through the back wall into another artery: already scored
    o.artery_punctured = true;
    puncture_s_first = l.s_in;
    o.punctured_artery = l.vessel;
    o.puncture_W = l.p_in;
    // A lumen shorter than the tenting along the needle is pressed flat: both walls are pierced.
    const bool transfixed = puncture_s >= l.s_out;
    o.tip_in_lumen = !transfixed && tip < l.s_out;
    if (!o.tip_in_lumen) {
      o.back_wall_crossed = true;
      o.back_wall_overshoot_m = std::isfinite(l.s_out) ? std::max(0.0, tip - l.s_out) : 0.0;
    }
  }
  // Lumens the shaft only grazes before the tip: a vein's is a venous injury; another artery's
  // (not the target's parent) before the arterial puncture is another vessel crossed.
  for (const NeedleCrossing& c : crossings) {
    if (c.kind != NeedleCrossing::Kind::kLumen || !c.graze || c.s_m >= tip) continue;
    if (std::find(o.lumens_entered.begin(), o.lumens_entered.end(), c.vessel) != o.lumens_entered.end()) continue;
    if (std::find(o.grazed.begin(), o.grazed.end(), c.vessel) != o.grazed.end()) continue;
    o.grazed.push_back(c.vessel);
    if (!c.artery) o.vein_crossed = true;
    const bool before_puncture = !o.artery_punctured || c.s_m < puncture_s_first;
    if (before_puncture && (!c.artery || c.vessel != truth.parent.vessel)) o.other_vessel_crossed = true;
  }
  // Where the artery was entered, against the safe segment and the femoral head.
  if (o.artery_punctured) {
    o.puncture_to_carina_m = ToCarina(truth, o.punctured_artery, o.puncture_W);
    o.puncture_to_cranial_limit_m = o.puncture_to_carina_m - truth.cranial_limit_m;
    if (truth.has_femoral_head) {
      const Eigen::Vector3d up = truth.up_W.normalized();
      Eigen::Vector3d d = o.puncture_W - truth.head_centre_W;
      d -= d.dot(up) * up;
      o.over_femoral_head = d.norm() < truth.head_radius_m;
    }
  }
  const bool in_parent = o.artery_punctured && o.punctured_artery == truth.parent.vessel;
  // A branch's lumen is below the bifurcation wherever it is entered: a puncture between the
  // centreline junction and the carina (positive along the branch's axis) is at the carina.
  const bool in_branch = o.artery_punctured && std::any_of(truth.branches.begin(), truth.branches.end(),
                                                           [&](const NeedleCentreline& b) {
                                                             return b.vessel == o.punctured_artery;
                                                           });
  if (in_branch) {
    o.puncture_to_carina_m = std::min(o.puncture_to_carina_m, 0.0);
    o.puncture_to_cranial_limit_m = o.puncture_to_carina_m - truth.cranial_limit_m;
  }
  const double d = o.puncture_to_carina_m;
  o.low_stick = in_branch || (o.artery_punctured && std::isfinite(d) && d < 0);
  o.high_stick = o.artery_punctured && std::isfinite(d) && d > truth.cranial_limit_m;
  o.needle_miss = !o.artery_punctured;
  o.cannulation_success = in_parent && !o.low_stick && !o.high_stick && o.tip_in_lumen && !o.vein_crossed &&
                          !o.other_vessel_crossed;
  return o;
}

}  // namespace bifurc
