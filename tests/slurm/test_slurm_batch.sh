#!/usr/bin/env bash
# A batch on a real Slurm cluster (tests/slurm/cluster: one node on 127.0.0.1, under a temporary
# folder), checked against the same manifest run in one process and by GNU parallel:
#
#  1. `sprout batch slurm M --out D --chunk 3 --submit`: 24 tasks, 8 array elements, and the
#     merge job after them (afterok).
#  2. One element is killed (SIGKILL) once the first of its three tasks is written: its other
#     tasks are missing (`sprout batch status`), the others are all there, and the merge job's
#     dependency can no longer be met; it is cancelled.
#  3. Submitted again: the array reruns only what is missing, the merge job runs and writes the
#     table.
#  4. `sprout batch run M` in one process, and GNU parallel (`--index {}`, one task a process)
#     with one task killed and `--resume-failed` after it.
#  5. The three tables hold every task once, in manifest order, and are the same byte for byte
#     but for the time column.
#
# usage: test_slurm_batch.sh SPROUT     Exit 0 passed, 1 failed, 77 skipped (what is missing said).
# SPROUT_KEEP_TEST_DIR=1 keeps the folder (its path is printed). Waits are for events, bounded
# by SPROUT_SLURM_TEST_WAIT seconds each (default 300, for slow sanitized builds), never sleeps
# of a guessed length.
set -euo pipefail

[[ $# -eq 1 ]] || {
  echo "usage: $0 SPROUT" >&2
  exit 2
}
sprout=$(readlink -f -- "$1")
here=$(cd -- "$(dirname -- "$0")" && pwd -P)
cluster=$here/cluster
limit=${SPROUT_SLURM_TEST_WAIT:-300}
PATH=$PATH:/usr/sbin

skip() {
  echo "SKIPPED: $*"
  exit 77
}
for program in munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo parallel; do
  command -v "$program" >/dev/null 2>&1 ||
    skip "$program is not installed (Debian: slurmctld slurmd slurm-client munge parallel)"
done
[[ $(id -u) -eq 0 ]] || skip "the test cluster's slurmd runs as root only (this is uid $(id -u))"
[[ -x $sprout ]] || {
  echo "FAIL: $sprout is not a program" >&2
  exit 1
}

work=$(mktemp -d "${TMPDIR:-/tmp}/sprout-slurm-test.XXXXXX")
cleanup() {
  "$cluster" stop "$work/cluster" >/dev/null 2>&1 || true
  if [[ -n ${SPROUT_KEEP_TEST_DIR:-} ]]; then
    echo "kept $work"
  else
    rm -rf -- "$work"
  fi
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

started=$(date +%s.%N)
step() {
  awk -v t0="$started" -v t1="$(date +%s.%N)" -v what="$*" \
    'BEGIN { printf "[%6.1f s] %s\n", t1 - t0, what }'
}
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/d1/slurm/logs/*.out; do
    [[ -s $log ]] && { echo "---- $log" >&2; tail -n 5 "$log" >&2; }
  done
  exit 1
}
# wait_until WHAT COMMAND...: until COMMAND succeeds, at most $limit s.
wait_until() {
  local what=$1 deadline=$((SECONDS + limit))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || fail "$what: not within $limit s"
    sleep 0.05
  done
}
gone() { [[ -z $(squeue -h -j "$1" -o %i 2>/dev/null) ]]; }
reason_is() { [[ $(squeue -h -j "$1" -o %r 2>/dev/null) == "$2" ]]; }
# Process $1 runs (a zombie has no command line; a /proc file's size says nothing).
running() { [[ -n $(tr -d '\0' 2>/dev/null <"/proc/$1/cmdline") ]]; }
# Process $1's environment holds every line $2...
has_env() {
  local environment line
  environment=$(tr '\0' '\n' 2>/dev/null <"/proc/$1/environ") || return 1
  shift
  for line; do [[ $'\n'$environment$'\n' == *$'\n'"$line"$'\n'* ]] || return 1; done
}
# The pids of the `sprout` processes whose environment holds every line $1...
sprout_with_env() {
  local pid
  for pid in $(pgrep -x sprout || true); do
    if has_env "$pid" "$@"; then echo "$pid"; fi
  done
  return 0
}
# Kills process $1 (SIGKILL) if it is still running and one of its results $2... is not written
# yet: it is stopped first, so that it cannot finish between the look and the kill. Returns 1,
# having let it go on, when it had ended or had written them all.
kill_mid_run() {
  local pid=$1
  shift
  kill -STOP "$pid" 2>/dev/null || return 1
  local result missing=0
  for result in "$@"; do [[ -e $result ]] || missing=1; done
  if ((missing)) && running "$pid"; then
    kill -KILL "$pid"
    return 0
  fi
  kill -CONT "$pid" 2>/dev/null || true
  return 1
}
rows() { tail -n +2 "$1" | wc -l; }
# The table without its time column ("seconds"): what must be the same however it was run.
timeless() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) drop[i] = ($i == "seconds") }
           { line = ""; for (i = 1; i <= NF; ++i) if (!drop[i]) line = line (line == "" ? "" : ",") $i
             print line }' "$1"
}

step "starting the cluster under $work/cluster"
"$cluster" start "$work/cluster" >/dev/null
export SLURM_CONF=$work/cluster/slurm.conf

cd "$work"
manifest=$work/tasks.jsonl
"$sprout" batch make --scenarios paper --seeders mspgpp,pso --seeds 1-6 --refine none,nlopt \
  --iterations 10 >"$manifest"
mapfile -t ids < <(sed -n 's/^{"id":"\([^"]*\)".*/\1/p' "$manifest")
[[ ${#ids[@]} -eq 24 ]] || fail "batch make wrote ${#ids[@]} tasks, not 24"
n=24
chunk=3
elements=8

# 1. Submit.
step "batch slurm --submit: $n tasks, chunk $chunk"
"$sprout" batch slurm "$manifest" --out d1 --chunk $chunk --submit >submit1.txt
array=$(awk '$1 == "array" && $2 == "job" { print $3 }' submit1.txt)
merge=$(awk '$1 == "merge" && $2 == "job" { print $3 }' submit1.txt)
[[ -n $array && -n $merge ]] || fail "no job ids in: $(cat submit1.txt)"
grep -q "^#SBATCH --array=0-$((elements - 1))$" d1/slurm/array.sbatch || fail "not 8 elements"

# 2. Kill one element once its first task is written. The candidates: the elements whose later
# tasks are refined (the slow ones), so that one is still running when it is stopped.
mapfile -t candidates < <(
  for ((k = 0; k < elements; ++k)); do
    first=$((k * n / elements)) end=$(((k + 1) * n / elements))
    slow=$(sed -n "$((first + 2)),${end}p" "$manifest" | grep -c '"refine":"nlopt"' || true)
    echo "$slow $k"
  done | sort -k1,1nr -k2,2n | awk '$1 > 0 { print $2 }'
)
victim=""
for k in "${candidates[@]}"; do
  first=$((k * n / elements)) end=$(((k + 1) * n / elements))
  results=()
  for ((i = first; i < end; ++i)); do results+=("d1/tasks/${ids[i]}.json"); done
  # Its process, once the element runs (or the element ended without being caught).
  element_running() {
    pid=$(sprout_with_env "SLURM_ARRAY_JOB_ID=$array" "SLURM_ARRAY_TASK_ID=$k")
    pid=${pid%%$'\n'*}
    [[ -n $pid ]] || [[ -e ${results[-1]} ]] || gone "$array"
  }
  first_written() { [[ -e ${results[0]} ]] || ! running "$pid"; }
  wait_until "element $k to start" element_running
  [[ -n $pid ]] || continue
  wait_until "element $k's first task" first_written
  if kill_mid_run "$pid" "${results[@]}"; then
    victim=$k
    break
  fi
done
[[ -n $victim ]] || fail "no element could be killed mid-run (all ended first)"
step "killed element $victim (pid $pid) after its first task"

wait_until "the array to end" gone "$array"
wait_until "the merge job to be left waiting" reason_is "$merge" DependencyNeverSatisfied
scancel "$merge"
wait_until "the merge job to be cancelled" gone "$merge"
[[ ! -e d1/table.csv ]] || fail "the merge job ran although an element failed"
missing=0
for result in "${results[@]}"; do [[ -e $result ]] || missing=$((missing + 1)); done
((missing >= 1)) || fail "element $victim wrote all its tasks"
status=0
"$sprout" batch status d1 >status1.txt || status=$?
((status == 1)) || fail "batch status exit $status, not 1, with tasks missing"
grep -q "$((n - missing)) done, 0 failed, $missing missing" status1.txt ||
  fail "batch status says '$(cat status1.txt)', not $missing missing"
step "batch status: $missing missing"

# 3. Submit again: only what is missing runs; then the merge job.
"$sprout" batch slurm "$manifest" --out d1 --chunk $chunk --submit >submit2.txt
array2=$(awk '$1 == "array" && $2 == "job" { print $3 }' submit2.txt)
merge2=$(awk '$1 == "merge" && $2 == "job" { print $3 }' submit2.txt)
[[ -n $array2 && -n $merge2 ]] || fail "no job ids in: $(cat submit2.txt)"
wait_until "the second array and its merge job" gone "$merge2"
scontrol show job "$merge2" >merge2.txt
grep -q "JobState=COMPLETED " merge2.txt && grep -q " ExitCode=0:0" merge2.txt ||
  fail "merge job $merge2: $(grep -o 'JobState=[A-Z_]*\|ExitCode=[0-9:]*' merge2.txt | xargs)"
[[ -s d1/table.csv && -s d1/table.json && -s d1/ompl.log ]] || fail "the merge job wrote no table"
"$sprout" batch status d1 >status2.txt || fail "after the rerun: $(cat status2.txt)"
for ((k = 0; k < elements; ++k)); do
  log=d1/slurm/logs/array-${array2}_$k.out
  if ((k == victim)); then
    grep -q "$missing done, 0 failed, 0 invalid, $((chunk - missing)) already there" "$log" ||
      fail "element $k of the rerun: $(tail -n 1 "$log")"
  else
    grep -q "0 done, 0 failed, 0 invalid, $chunk already there" "$log" ||
      fail "element $k of the rerun ran tasks again: $(tail -n 1 "$log")"
  fi
done
step "submitted again: $missing task(s) run, the merge job wrote d1/table.csv"

# 4. The same manifest in one process, and by GNU parallel with one task killed.
"$sprout" batch run "$manifest" --out d2 --jobs 2 --quiet
"$sprout" batch merge d2 --out d2/table.csv --quiet
step "batch run in one process"

parallel_run() {
  SPROUT_TEST_PARALLEL=$work parallel --will-cite --joblog "$work/d3.joblog" "$@" -j 2 \
    "$sprout" batch run "$manifest" --out d3 --quiet --index {} ::: $(seq 0 $((n - 1)))
}
parallel_run &
parallel_pid=$!
killed=""
try_parallel_kill() {
  local p k
  for p in $(sprout_with_env "SPROUT_TEST_PARALLEL=$work"); do
    k=$(tr '\0' '\n' 2>/dev/null <"/proc/$p/cmdline" | sed -n '/^--index$/{n;p;}') || continue
    [[ -n $k ]] || continue
    if kill_mid_run "$p" "d3/tasks/${ids[k]}.json"; then
      killed=$k
      return 0
    fi
  done
  ! kill -0 "$parallel_pid" 2>/dev/null
}
wait_until "a task of GNU parallel to kill" try_parallel_kill
status=0
wait "$parallel_pid" || status=$?
[[ -n $killed ]] || fail "GNU parallel ended before one of its tasks could be killed"
((status == 1)) || fail "GNU parallel exit $status, not 1 (one job failed)"
[[ ! -e d3/tasks/${ids[killed]}.json ]] || fail "the killed task $killed left its result"
parallel_run --resume-failed
"$sprout" batch status d3 >status3.txt || fail "after --resume-failed: $(cat status3.txt)"
[[ $(awk 'NR > 1' d3.joblog | wc -l) -eq $((n + 1)) ]] ||
  fail "the joblog has $(awk 'NR > 1' d3.joblog | wc -l) runs, not $((n + 1)): $(cat d3.joblog)"
"$sprout" batch merge d3 --out d3/table.csv --quiet
step "GNU parallel: task $killed killed, run again by --resume-failed"

# 5. Every task once, in manifest order; the same tables but for the times.
for table in d1/table.csv d2/table.csv d3/table.csv; do
  [[ $(rows "$table") -eq $n ]] || fail "$table has $(rows "$table") rows, not $n"
  column=$(head -n 1 "$table" | tr ',' '\n' | grep -nx id | cut -d: -f1)
  [[ $(tail -n +2 "$table" | cut -d, -f"$column") == "$(printf '%s\n' "${ids[@]}")" ]] ||
    fail "$table: not every task once in manifest order"
  grep -q ',done,' "$table" || fail "$table: no task done"
  ! grep -q ',failed,' "$table" || fail "$table: a task failed"
done
[[ ,$(head -n 1 d1/table.csv), == *,seconds,* ]] || fail "no 'seconds' column to leave out"
timeless d1/table.csv >slurm.csv
timeless d2/table.csv >process.csv
timeless d3/table.csv >parallel.csv
cmp slurm.csv process.csv || fail "Slurm's table and one process's differ: $(diff slurm.csv process.csv | head)"
cmp slurm.csv parallel.csv || fail "Slurm's table and GNU parallel's differ: $(diff slurm.csv parallel.csv | head)"
step "the three tables are the same but for 'seconds'"
echo "PASSED"
