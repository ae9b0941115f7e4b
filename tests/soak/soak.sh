#!/usr/bin/env bash
# Random kills: a campaign SIGKILLed at random moments, resumed after each, must end with the
# results digest of a run never interrupted, every run stored once. The same for a sharded
# campaign merged after its shards were killed, and for a killed merge.
#
#   tests/soak/soak.sh FDIBENCH [--kills N] [--samples M] [--seed S] [--work DIR]
#
# N kills (default 20) of `fdibench run --resume` on a campaign of 2 x M runs (default M = 200;
# 10 s cruises, two estimators). The moments are drawn from --seed (default 1), so a failure can
# be rerun. FDIBENCH_TEST_COMMIT_DELAY_MS holds every batch's transaction open before its COMMIT,
# so that many kills land inside a commit (counted from the store's "committing" lines). Prints
# the counts; exit 0 when every digest equals the uninterrupted run's, 1 otherwise.
# `make soak` runs it in full; ctest runs a short version (soak.short: 5 kills).
set -euo pipefail

usage() { sed -n '6,13p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 1 ]] || usage
fdibench=$(readlink -f "$1"); shift
kills=20 samples=200 seed=1 work=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --kills) kills=$2; shift 2 ;;
    --samples) samples=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    *) echo "soak.sh: unknown option '$1'" >&2; usage ;;
  esac
done
[[ -x "$fdibench" ]] || { echo "soak.sh: $fdibench is not an executable" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
if [[ -z "$work" ]]; then
  work=$(mktemp -d "${TMPDIR:-/tmp}/fdibench-soak-XXXXXX")
  trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"
cd "$work"
RANDOM=$seed

cat > flight.yaml <<YAML
aircraft: $here/scenarios/aircraft/b747.yaml
initial: {altitude_ft: 35000, mach: 0.8, heading_deg: 90, trim: level}
duration_s: 10
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
YAML
cat > estimators.yaml <<YAML
estimators:
  - {type: kinematic_aekf, name: aekf}
  - {type: triplex_voter, name: voter}
YAML
cat > fault.yaml <<YAML
name: runaway
max_detection_time_s: 4
faults:
  - {channel: alpha, sensors: [1, 2], type: runaway, rate_deg_per_s: 3, onset_s: 5}
YAML
cat > soak.yaml <<YAML
seed: 7
flights: [{name: cruise, file: flight.yaml}]
sensors: $here/scenarios/sensors/default.yaml
estimators: estimators.yaml
dispersions:
  monte_carlo:
    runs: $samples
    draw: {mass_kg: {uniform: [260000, 320000]}, alpha_noise_scale: {uniform: [0.5, 2]}}
fault_cases: [{file: fault.yaml, name: runaway}, {name: fault-free}]
histories: {per_fault_case: 2}
YAML
runs=$((2 * samples))

digest() { "$fdibench" list "$1" | awk '$1 == "digest" {print $2}'; }
stored() { "$fdibench" list "$1" | awk '$1 == "runs" {print $2}'; }

# A random pause in [lo, hi) seconds, from the seeded RANDOM.
pause() { awk -v r=$RANDOM -v lo="$1" -v hi="$2" 'BEGIN {printf "%.3f", lo + (hi - lo) * r / 32768}'; }

in_commit=0 early=0
# Starts `fdibench ARGS...` with the slow commit, kills it after a random pause, waits for it.
kill_one() {
  local log=$1; shift
  FDIBENCH_TEST_COMMIT_DELAY_MS=150 "$fdibench" "$@" > /dev/null 2> "$log" &
  local pid=$!
  sleep "$(pause 0.15 1.2)"
  if kill -9 "$pid" 2> /dev/null; then
    wait "$pid" 2> /dev/null || true
    if [[ "$(grep '^fdibench-test:' "$log" | tail -n 1)" == "fdibench-test: committing"* ]]; then
      in_commit=$((in_commit + 1))
    fi
  else
    wait "$pid" 2> /dev/null || true
    early=$((early + 1))
  fi
}

failures=0
check() {  # check WHAT DB EXPECTED_DIGEST
  local d n
  d=$(digest "$2") n=$(stored "$2")
  if [[ "$d" == "$3" && "$n" == "$runs" ]]; then
    echo "soak: $1: digest $d, $n runs: equal to the uninterrupted run"
  else
    echo "soak: $1: FAILED: digest $d (expected $3), $n runs stored (expected $runs)"
    failures=$((failures + 1))
  fi
}

echo "soak: $runs runs, $kills kills, seed $seed, in $work"
"$fdibench" run soak.yaml --db reference.db --quiet > /dev/null 2> reference.err
reference=$(digest reference.db)

# 1. One database, killed N times, resumed after each.
for ((k = 1; k <= kills; ++k)); do kill_one "kill-$k.err" run soak.yaml --db killed.db --resume --quiet; done
"$fdibench" run soak.yaml --db killed.db --resume --quiet > /dev/null 2> final.err
echo "soak: run: $kills kills, $in_commit inside a commit, $early after the campaign had finished"
check "run killed $kills times" killed.db "$reference"

# 2. Two shards, each killed N/2 times, then merged; 3. a merge killed, then made again.
in_commit=0 early=0
for shard in 1 2; do
  for ((k = 1; k <= (kills + 1) / 2; ++k)); do
    kill_one "shard-$shard-$k.err" run soak.yaml --shard "$shard/2" --db "shard-$shard.db" --resume --quiet
  done
  "$fdibench" run soak.yaml --shard "$shard/2" --db "shard-$shard.db" --resume --quiet > /dev/null 2> "final-$shard.err"
done
echo "soak: shards: $((2 * ((kills + 1) / 2))) kills, $in_commit inside a commit, $early after the shard had finished"
in_commit=0 early=0
for ((k = 1; k <= 3; ++k)); do
  kill_one "merge-$k.err" merge merged.db shard-1.db shard-2.db
  # A killed merge leaves no merged.db, or (killed after its rename) a whole one; never a part.
  if [[ -e merged.db && "$(digest merged.db)" != "$reference" ]]; then
    echo "soak: FAILED: a killed merge left an incomplete merged.db (it is written as merged.db.partial and renamed once whole)"
    failures=$((failures + 1))
  fi
  rm -f merged.db merged.db-wal merged.db-shm  # made again below
done
echo "soak: merge: 3 kills, $in_commit inside a commit, $early after the merge had finished"
"$fdibench" merge merged.db shard-1.db shard-2.db > /dev/null
check "shards killed, then merged" merged.db "$reference"

[[ $failures -eq 0 ]] || exit 1
