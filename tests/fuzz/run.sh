#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz/ (built by `make fuzz` in BUILD) and prints, per
# target, the executions, the corpus and the findings.
#
#   tests/fuzz/run.sh BUILD [--runs N] [--seconds S] [--seed R] [--targets "A B"] [--jobs J] [--work DIR]
#   tests/fuzz/run.sh BUILD --report [--runs N] [--work DIR]    (the last run's table again)
#   tests/fuzz/run.sh BUILD --save [--targets "A B"] [--work DIR] (grown corpora into the saved ones)
#
# Each target runs until N executions (--runs, default 1000000) or S seconds (--seconds, default
# no limit), whichever comes first, J targets at a time (default: the cores). With --seed, the
# mutations are drawn from R (CI's run; libFuzzer's choices still depend a little on timing, so
# two runs try nearly, not exactly, the same inputs). A target's corpus grows in
# DIR/corpus/TARGET (default DIR: BUILD/fuzz-work, kept between runs), started from the saved
# corpus tests/fuzz/corpus/TARGET and the repository's seeds: the scenario files, the bad-file
# corpora (tests/data/bad*), the recorded flights' CSVs. A crash, a sanitizer report, an uncaught
# exception, a leak, an input over 20 s (a hang) or over 2 GB is a finding: libFuzzer stops that
# target and leaves the input in DIR/findings/. Exit 0 when no target found anything (and each
# ran its N executions when no --seconds cut it short), 1 otherwise.
set -euo pipefail

usage() { sed -n '5,18p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 1 && "$1" != -h && "$1" != --help ]] || usage
build=$(readlink -f "$1"); shift
runs=1000000 seconds=0 seed="" targets="" only_report=0 save=0 jobs=$(nproc) work=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --targets) targets=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --report) only_report=1; shift ;;
    --save) save=1; shift ;;
    *) echo "run.sh: unknown option '$1'" >&2; usage ;;
  esac
done
for n in "$runs" "$seconds" "$jobs" ${seed:+"$seed"}; do
  [[ "$n" =~ ^[0-9]+$ ]] || { echo "run.sh: '$n' is not a whole number" >&2; exit 2; }
done
here=$(cd "$(dirname "$0")/../.." && pwd)
fuzz_bin="$build/tests/fuzz"
[[ -d "$fuzz_bin" ]] || { echo "run.sh: no fuzz targets in $build (build them with make fuzz)" >&2; exit 2; }
if [[ -z "$targets" ]]; then
  targets=$(cd "$fuzz_bin" && ls fuzz_* | grep -v '\.' | sed 's/^fuzz_//' | sort | tr '\n' ' ')
fi
work=${work:-$build/fuzz-work}
mkdir -p "$work/corpus" "$work/findings" "$work/logs" "$work/seeds"

yaml_seeds=("$here"/scenarios/{aircraft,campaigns,estimators,faults,flights,sensors,recorded} "$here"/tests/data/{bad,bad-*,campaigns,recorded})

# The recorded_csv target reads a selector byte (which of its flight files), then the CSV: each
# CSV of the repository, under each selector (the library's long truth cut to its first rows).
csv_seeds() {
  local dir="$work/seeds/recorded_csv" f i
  mkdir -p "$dir"
  for f in "$here"/tests/data/{recorded,bad-recorded}/*.csv "$here"/scenarios/recorded/*.csv; do
    for i in 0 1 2; do
      { printf "\\x0$i"; head -n 30 "$f"; } > "$dir/$i-$(basename "$f")"
    done
  done
  echo "$dir"
}

seeds_of() {
  case "$1" in
    *_file) printf '%s\n' "${yaml_seeds[@]}" ;;
    recorded_csv) csv_seeds ;;
    *) ;;  # units, results_db: their saved corpus only
  esac
}

# The options of a target: a results database needs room for a whole SQLite file.
options_of() {
  case "$1" in
    results_db) echo "-max_len=65536" ;;
    *) echo "-max_len=20000" ;;
  esac
}

fuzz_one() {
  local t=$1 bin="$fuzz_bin/fuzz_$1" log="$work/logs/$1.log"
  [[ -x "$bin" ]] || { echo "run.sh: no target fuzz_$t in $fuzz_bin" >&2; return 1; }
  mkdir -p "$work/corpus/$t"
  rm -f "$work/findings/$t"-*  # the last run's, reported then; this run's table is about this run
  local saved=()
  [[ -d "$here/tests/fuzz/corpus/$t" ]] && saved=("$here/tests/fuzz/corpus/$t")
  local limit=()
  [[ "$seconds" -gt 0 ]] && limit=(-max_total_time="$seconds")
  [[ -n "$seed" ]] && limit+=(-seed="$seed")
  local seeds
  mapfile -t seeds < <(seeds_of "$t")
  # shellcheck disable=SC2046
  "$bin" -runs="$runs" "${limit[@]}" -timeout=20 -rss_limit_mb=2048 $(options_of "$t") \
    -print_final_stats=1 -artifact_prefix="$work/findings/$t-" \
    "$work/corpus/$t" "${saved[@]}" "${seeds[@]}" > "$log" 2>&1 || true
}

# The table of the last run in DIR, from its logs (--report prints it again without fuzzing).
report() {
  local status=0 short=0 t log execs rate rss corpus found
  printf '\n| target | executions | exec/s | corpus | peak RSS MB | findings |\n|---|---:|---:|---:|---:|---|\n'
  for t in $targets; do
    log="$work/logs/$t.log"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" 2>/dev/null | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" 2>/dev/null | tail -1)
    rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" 2>/dev/null | tail -1)
    corpus=$(find "$work/corpus/$t" -type f 2>/dev/null | wc -l)
    found=$(cd "$work/findings" && ls "$t"-* 2>/dev/null | tr '\n' ' ' || true)
    if [[ -n "$found" ]]; then
      status=1
    elif [[ -z "$execs" ]]; then
      found="did not finish: see the log"; short=1
    elif [[ "$seconds" -eq 0 && "$execs" -lt "$runs" ]]; then
      found="stopped at $execs of $runs executions: see the log"; short=1
    else
      found=none
    fi
    printf '| %s | %s | %s | %s | %s | %s |\n' "$t" "${execs:-?}" "${rate:-?}" "$corpus" "${rss:-?}" "$found"
  done
  if [[ $status -ne 0 ]]; then
    echo "run.sh: FINDINGS (inputs in $work/findings/, logs in $work/logs/)"
  elif [[ $short -ne 0 ]]; then
    echo "run.sh: no findings, but a target stopped short of its executions (logs in $work/logs/)"; status=1
  else
    echo "run.sh: no findings"
  fi
  return $status
}

# --save: the grown corpus of each target, minimized with the saved one (libFuzzer -merge=1: the
# fewest inputs that keep every feature), becomes the saved corpus that CI starts from. A results
# database is a whole SQLite file (30 kB and more; the minimized set is over 10 MB), so that
# target's saved corpus keeps its seeds and gains only the merged inputs under 20 kB.
save_corpora() {
  local t merged saved
  for t in $targets; do
    saved="$here/tests/fuzz/corpus/$t"
    mkdir -p "$saved"
    merged=$(mktemp -d "${TMPDIR:-/tmp}/fdibench-fuzz-merge-XXXXXX")
    "$fuzz_bin/fuzz_$t" -merge=1 $(options_of "$t") "$merged" "$saved" "$work/corpus/$t" > "$work/logs/$t.merge.log" 2>&1 ||
      { echo "run.sh: merging $t failed: see $work/logs/$t.merge.log" >&2; rm -rf "$merged"; return 1; }
    if [[ "$t" == results_db ]]; then
      find "$merged" -type f -size -20000c -exec cp {} "$saved/" \;
    else
      find "$saved" -type f -delete
      cp "$merged"/* "$saved/" 2>/dev/null || true
    fi
    rm -rf "$merged"
    echo "run.sh: $t: $(find "$saved" -type f | wc -l) inputs saved in tests/fuzz/corpus/$t"
  done
}

# In a function, read whole before it runs: an edit of this file during a long run cannot reach it.
main() {
  if [[ $save -eq 1 ]]; then
    save_corpora
    return
  fi
  if [[ $only_report -eq 0 ]]; then
    local running=0 t
    for t in $targets; do
      echo "run.sh: fuzzing $t (log: $work/logs/$t.log)"
      fuzz_one "$t" &
      running=$((running + 1))
      if [[ $running -ge $jobs ]]; then wait -n || true; running=$((running - 1)); fi
    done
    wait
  fi
  report
}

main
