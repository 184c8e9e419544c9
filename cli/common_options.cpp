#include "common_options.hpp"

#include <iostream>
#include <ostream>

#include "plugin_options.hpp"

namespace sprout::cli {

void add_common_options(CLI::App& command, CommonOptions& o, const CommonOptionHelp& help) {
  CLI::App* group = command.add_option_group("Common options", "the same on every command");
  group->add_flag("--quiet,-q", o.quiet, "No summary or progress on stderr (errors still print)");
  group->add_flag("--json", o.json, help.json);
  group->add_option("--out", o.out, help.out);
  add_plugin_option(*group, o.plugins);
  group->add_flag("--progress", o.progress,
                  "Show progress on stderr even when it is not a terminal (runs over 1 s show it "
                  "on a terminal anyway)");
}

std::ostream& summary_stream(const CommonOptions& o) {
  // A stream without a buffer: every write fails quietly and costs nothing.
  static std::ostream discard(nullptr);
  return o.quiet ? discard : std::cerr;
}

}  // namespace sprout::cli
