#include "pipeline/formats/markups.h"

#include "pipeline/core/file_io.h"
#include "pipeline/formats/slicer_sequence.h"

namespace bifurc::formats {

nlohmann::json MarkupsJson(const std::string& name, const std::vector<MarkupPoint>& points) {
  using json = nlohmann::json;
  json cps = json::array();
  for (size_t i = 0; i < points.size(); ++i) {
    const MarkupPoint& p = points[i];
    cps.push_back({{"id", std::to_string(i + 1)},
                   {"label", p.label},
                   {"description", p.description},
                   {"associatedNodeID", ""},
                   {"position", {p.p_mm.x(), p.p_mm.y(), p.p_mm.z()}},
                   {"selected", true},
                   {"locked", true},
                   {"visibility", true},
                   {"positionStatus", "defined"}});
  }
  json markup{{"type", "Fiducial"},
              {"name", name},
              {"coordinateSystem", "LPS"},
              {"coordinateUnits", "mm"},
              {"locked", true},
              {"fixedNumberOfControlPoints", false},
              {"labelFormat", "%N-%d"},
              {"controlPoints", cps},
              {"measurements", json::array()}};
  return {{"@schema",
           "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
           "markups-schema-v1.0.3.json#"},
          {"markups", json::array({markup})}};
}

void WriteMarkups(const std::string& path, const std::string& name, const std::vector<MarkupPoint>& points) {
  WriteFileAtomic(path, MarkupsJson(name, points).dump(2) + "\n");
}

}  // namespace bifurc::formats
