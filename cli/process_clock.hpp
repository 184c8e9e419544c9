#pragma once
// The command's own clock, from the start of main() to its exit: `--time-limit T` holds for the
// whole process (scenario and DEM loading, planning, writing the files), not for the plan alone,
// so the plan gets what is left of T once the inputs are read (docs/cli.md, `--time-limit`).
namespace sprout::cli {

void mark_process_start();            // first thing in main()
double seconds_since_process_start();  // 0 before mark_process_start()

// What a plan limited to `limit` seconds for the whole process may spend itself: the limit less
// the time spent so far and a reserve for writing the outputs and exiting. Never below 1 ms, so
// that an overdrawn limit still plans (a seeder's first iteration) rather than failing.
double plan_time_left(double limit);

}  // namespace sprout::cli
