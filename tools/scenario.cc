#include "tools/scenario.h"

#include "pipeline/check.h"

namespace bifurc {

namespace {
Scenario ReadScenarioNode(YAML::Node root, YamlSource* source,
                          const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) ApplyOverride(&root, o, source);
  Scenario s;
  if (root && !root.IsNull() && !root.IsMap())
    throw InputError(source->file_name + ": a scenario must be a mapping of sections");
  // The pipeline section starts from the preset it names before its own keys apply.
  YAML::Node pipeline_node = root && root.IsMap() ? root["pipeline"] : YAML::Node();
  s.pipeline = ReadPipelineConfig(pipeline_node, "pipeline", "pigs", source);
  ReadConfig(root, "", source, &s);
  return s;
}
}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  YamlSource source{path, {}, {}};
  const YAML::Node root = ParseYamlFile(path);
  // An empty file is more likely a truncated copy than a wish for every default.
  if (!root || root.IsNull())
    throw InputError(path + ": empty file (a scenario names at least one section; {} keeps every default)");
  return ReadScenarioNode(root, &source, overrides);
}

Scenario ParseScenario(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides) {
  YamlSource source{name, {}, {}};
  return ReadScenarioNode(ParseYamlText(text, name), &source, overrides);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  return EmitYaml(YamlWriter::Write(scenario)) + "\n";
}

}  // namespace bifurc
