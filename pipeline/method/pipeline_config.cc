#include "pipeline/method/pipeline_config.h"

#include <algorithm>

#include "pipeline/core/check.h"

namespace bifurc {

std::vector<std::string> PipelinePresetNames() { return {"pigs", "phantom", "pig4"}; }

PipelineConfig PipelinePreset(const std::string& name) {
  // Paper Table "Empirically determined hyper-parameters". Every preset uses the readings
  // documented in docs/pipeline.md: erode (not the box formula), per-segment stop, plain
  // distance, bounding box padded by 10 mm, gating after solving.
  PipelineConfig c;  // defaults are the pigs column
  c.preset = name;
  if (name == "pigs") return c;
  if (name == "phantom") {
    c.delta_n_px = 8;
    c.delta_s_px = 23;
    c.delta_bd_mm = 40;
    return c;
  }
  if (name == "pig4") {  // the "abnormal" pig: delta_t 0.1 s, delta_bd 20 mm
    c.delta_t_s = 0.1;
    c.delta_bd_mm = 20;
    return c;
  }
  std::string known;
  for (const auto& n : PipelinePresetNames()) known += (known.empty() ? "" : " | ") + n;
  throw InputError("unknown pipeline preset '" + name + "' (known: " + known + ")");
}

void PipelineConfig::Validate() const {
  const auto names = PipelinePresetNames();
  if (std::find(names.begin(), names.end(), preset) == names.end())
    throw ValidationError("preset", "must be one of pigs | phantom | pig4", preset);
  if (delta_n_px >= delta_s_px)
    throw ValidationError("delta_n_px",
                          "must be below delta_s_px (segments are eroded to below delta_s_px "
                          "before the noise test)",
                          delta_n_px);
}

PipelineConfig ReadPipelineConfig(const YAML::Node& node, const std::string& path,
                                  const std::string& default_preset, YamlSource* source) {
  std::string preset = default_preset;
  if (node && node.IsMap() && node["preset"]) {
    const YAML::Node p = node["preset"];
    const auto names = PipelinePresetNames();
    if (!p.IsScalar() || std::find(names.begin(), names.end(), p.Scalar()) == names.end())
      throw InputError(source->LocationOf(path + ".preset", p) + ": " + path +
                       ".preset: must be one of pigs | phantom | pig4 (got " +
                       (p.IsScalar() ? Printable(p.Scalar()) : std::string("a non-scalar")) + ")");
    preset = p.Scalar();
  }
  PipelineConfig config = PipelinePreset(preset);
  ReadConfig(node, path, source, &config);
  return config;
}

}  // namespace bifurc
