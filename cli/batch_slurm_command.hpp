#pragma once
// `sprout batch slurm MANIFEST --out DIR [--chunk C] [--max-running K] [--submit] [--sprout PATH]
// [-- sbatch options...]`: writes DIR/slurm/array.sbatch, a job array whose elements run blocks of
// at most C tasks of the manifest with `sprout batch run`, and DIR/slurm/merge.sbatch, which
// merges the results; with --submit, submits both, the merge job after the array
// (--dependency=afterok). docs/batch.md, "On a cluster".
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace sprout::cli {

// Adds `slurm` to the `batch` subcommand.
Command add_batch_slurm_command(CLI::App& batch);

}  // namespace sprout::cli
