/// @file
/// `bifurc keys`: prints the scenario key reference (every key, type, default, allowed values).

#include <iostream>

#include "tools/cli/commands.h"
#include "tools/runner/scenario.h"

namespace bifurc::cli {

void AddKeysCommand(CLI::App* app) {
  auto section = std::make_shared<std::string>();
  CLI::App* cmd = app->add_subcommand(
      "keys", "Print the scenario key reference as a Markdown table (docs/scenario-keys.md).");
  cmd->add_option("section", *section, "only keys starting with this prefix (e.g. pipeline)");
  cmd->callback([section]() {
    std::vector<KeyDoc> rows;
    for (const KeyDoc& k : KeyDocWriter::List(Scenario{}, ""))
      if (section->empty() || k.key.rfind(*section, 0) == 0) rows.push_back(k);
    if (rows.empty()) throw InputError("keys " + *section + ": no such section");
    std::cout << KeyDocsMarkdown(rows);
  });
}

}  // namespace bifurc::cli
