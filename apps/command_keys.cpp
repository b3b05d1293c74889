// `wheelset keys`: every key a scenario file may set (docs/scenario.md), from the schema that
// the reader and the writers use: section.key, rule and meaning; with --markdown the key
// tables of docs/scenario.md (type or unit, default, rule, meaning).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "wheelset/results/scenario_toml.hpp"

namespace wheelset::app {

void register_keys(CLI::App& app) {
  auto* cmd = app.add_subcommand("keys", "List every scenario key with its rule and meaning; --markdown: the key "
                                         "tables of docs/scenario.md, with type, unit and default");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Print the key tables of docs/scenario.md exactly as the document holds them");
  cmd->callback([markdown] {
    if (*markdown) {
      std::fputs(results::scenario_keys_markdown().c_str(), stdout);
      return;
    }
    for (const input::ScenarioKey& k : input::scenario_keys()) {
      if (!k.documented) continue;
      std::printf("%-34s %s%s%s\n", k.full_name().c_str(), k.rule.c_str(), k.meaning.empty() ? "" : "  ",
                  k.meaning.c_str());
    }
  });
}

}  // namespace wheelset::app
