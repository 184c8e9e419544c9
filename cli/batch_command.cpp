// `sprout batch make|run|status|merge ...`: the subcommands of a batch, each in a file of its own.
#include <vector>

#include "batch_commands.hpp"
#include "batch_slurm_command.hpp"

namespace sprout::cli {

Command add_batch_command(CLI::App& app) {
  auto* batch = app.add_subcommand(
      "batch", "Campaigns of plans: make a manifest, run it (resumable, sharded), merge results");
  batch->require_subcommand(1);
  // One line per subcommand: more join here (for example a cluster scheduler's front end).
  auto commands = std::make_shared<std::vector<Command>>(std::vector<Command>{
      add_batch_make_command(*batch),
      add_batch_run_command(*batch),
      add_batch_status_command(*batch),
      add_batch_merge_command(*batch),
      add_batch_slurm_command(*batch),
  });
  return {batch, [commands] {
            for (const auto& command : *commands) {
              if (command.app->parsed()) return command.run();
            }
            return 2;  // require_subcommand(1) leaves CLI11 to refuse this before
          }};
}

}  // namespace sprout::cli
