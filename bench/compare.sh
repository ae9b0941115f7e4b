#!/usr/bin/env bash
# Compare two commits' speed in one sitting: build both, then time them alternately (A B, B A,
# A B, ...) and print each figure's median per commit and the ratio NEW/OLD. On a shared machine
# whose speed moves 1.5-2x from one day to the next, only such a ratio is a result.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: bench/compare.sh [options] OLD NEW

Builds the commits OLD and NEW (any git revision: a hash, a tag, main~3) in temporary trees
(Release, the ccache reused when there is one), then runs, for each of --pairs pairs, both sides
in alternating order (A B, then B A, ...): the campaign (wall and CPU time of `fdibench run`) and,
if --bench is given, the Google Benchmarks it selects (each benchmark's CPU time per iteration).
Prints, per figure, the median of each side, the ratio of the medians NEW/OLD and the median of
the per-pair ratios, with the machine's state (cores, load before and after). Nothing of the
repository is changed: the trees are `git archive` exports under --work, removed at the end
unless --keep.

Options:
  --pairs K          pairs of runs (default 5)
  --campaign FILE    campaign file to time, relative to the tree
                     (default scenarios/campaigns/van-eykeren-chu-table2.yaml)
  --no-campaign      time no campaign (benchmarks only)
  --threads N        --threads of fdibench run (default: its own, every core)
  --bench REGEX      also run fdibench_bench --benchmark_filter=REGEX
  --work DIR         where the trees and results go (default: a new folder in $TMPDIR or /tmp);
                     a folder given must be new, empty or one this script made before
  --keep             keep the trees and the raw measurements
  -h, --help         this text

Example:
  bench/compare.sh --pairs 5 --bench 'estimator/kinematic_aekf' 399dcf1 HEAD
Output: the measurements (one per line: side, pair, figure, value) in WORK/measurements.tsv and
the summary on standard output (bench/compare_summary.py).
EOF
}

die() { echo "bench/compare.sh: $*" >&2; exit 2; }

pairs=5 campaign=scenarios/campaigns/van-eykeren-chu-table2.yaml threads="" bench="" work="" keep=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --pairs) [[ $# -ge 2 ]] || die "--pairs needs a number"; pairs=$2; shift 2 ;;
    --campaign) [[ $# -ge 2 ]] || die "--campaign needs a file"; campaign=$2; shift 2 ;;
    --no-campaign) campaign=""; shift ;;
    --threads) [[ $# -ge 2 ]] || die "--threads needs a number"; threads=$2; shift 2 ;;
    --bench) [[ $# -ge 2 ]] || die "--bench needs a regular expression"; bench=$2; shift 2 ;;
    --work) [[ $# -ge 2 ]] || die "--work needs a folder"; work=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    -*) die "unknown option '$1' (bench/compare.sh --help lists them)" ;;
    *) break ;;
  esac
done
[[ $# -eq 2 ]] || die "expected two commits, OLD and NEW (got $#); bench/compare.sh --help"
[[ "$pairs" =~ ^[1-9][0-9]*$ ]] || die "--pairs must be a positive whole number (got '$pairs')"
[[ -z "$threads" || "$threads" =~ ^[1-9][0-9]*$ ]] || die "--threads must be a positive whole number (got '$threads')"
[[ -n "$campaign" || -n "$bench" ]] || die "nothing to time: --no-campaign without --bench"

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel) || die "bench/compare.sh must run from a git checkout"
resolve() {
  git -C "$repo" rev-parse --verify --quiet "$1^{commit}" ||
    die "'$1' is not a commit of $repo (a hash, a tag or a branch, e.g. HEAD~1)"
}
old=$(resolve "$1") new=$(resolve "$2")

if [[ -z "$work" ]]; then work=$(mktemp -d "${TMPDIR:-/tmp}/fdibench-compare.XXXXXX"); fi
# The trees A and B are removed and remade: only in a folder this script made (its marker file),
# never in someone's own folder.
if [[ -e "$work" && -n "$(ls -A "$work" 2> /dev/null)" && ! -e "$work/.fdibench-compare" ]]; then
  die "--work $work is not empty and not a folder of bench/compare.sh (no .fdibench-compare in it): give a new or empty folder"
fi
mkdir -p "$work" && touch "$work/.fdibench-compare"
cleanup() { if [[ $keep -eq 0 ]]; then rm -rf "$work/A" "$work/B"; fi; }
trap cleanup EXIT

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
build() {  # side commit
  local dir=$work/$1
  rm -rf "$dir" && mkdir -p "$dir"
  git -C "$repo" archive "$2" | tar -x -C "$dir"
  echo "building $1 = ${2:0:12} in $dir" >&2
  # Paths relative to the tree in ccache's keys: B's build reuses A's objects for the files the two
  # commits share.
  export CCACHE_BASEDIR=$dir
  cmake -S "$dir" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > "$work/$1-configure.log" 2>&1 ||
    die "configuring $1 (${2:0:12}) failed: $work/$1-configure.log"
  local targets=(fdibench)
  [[ -n "$bench" ]] && targets+=(fdibench_bench)
  cmake --build "$dir/build" --target "${targets[@]}" > "$work/$1-build.log" 2>&1 ||
    die "building $1 (${2:0:12}) failed: $work/$1-build.log"
  if [[ -n "$campaign" && ! -f "$dir/$campaign" ]]; then die "$1 (${2:0:12}) has no campaign file $campaign"; fi
}
build A "$old"
build B "$new"

tsv=$work/measurements.tsv
printf 'side\tpair\tfigure\tvalue\n' > "$tsv"
run_side() {  # side pair
  local dir=$work/$1
  if [[ -n "$campaign" ]]; then
    local args=(run "$campaign" --db "$work/$1.db" --force --quiet)
    [[ -n "$threads" ]] && args+=(--threads "$threads")
    # bash's own `time` (no package needed): wall, user and system seconds of the command.
    local TIMEFORMAT='%R %U %S' wall user sys
    { time (cd "$dir" && build/cli/fdibench "${args[@]}" > /dev/null 2> "$work/$1-run.log"); } 2> "$work/$1-time.txt" ||
      die "$1's campaign failed (pair $2): $work/$1-run.log"
    read -r wall user sys < "$work/$1-time.txt"
    printf '%s\t%s\tcampaign wall s\t%s\n' "$1" "$2" "$wall" >> "$tsv"
    printf '%s\t%s\tcampaign CPU s\t%s\n' "$1" "$2" "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" >> "$tsv"
    rm -f "$work/$1.db" "$work/$1.db-wal" "$work/$1.db-shm"
  fi
  if [[ -n "$bench" ]]; then
    local before
    before=$(wc -l < "$tsv")
    "$dir/build/bench/fdibench_bench" --benchmark_filter="$bench" --benchmark_format=csv 2> /dev/null |
      awk -F, -v side="$1" -v pair="$2" '
        $1 == "name" { for (i = 1; i <= NF; i++) col[$i] = i; next }
        ("cpu_time" in col) && NF >= col["cpu_time"] {
          name = $1; gsub(/"/, "", name)
          printf "%s\t%s\t%s %s\t%s\n", side, pair, name, $(col["time_unit"]), $(col["cpu_time"]) }' >> "$tsv" ||
      die "$1's benchmarks failed (pair $2)"
    [[ $(wc -l < "$tsv") -gt $before ]] ||
      die "--bench '$bench' selects no benchmark of $1 (names end in /process_time; $dir/build/bench/fdibench_bench --benchmark_list_tests lists them)"
  fi
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg 2> /dev/null || echo "?")
for ((p = 1; p <= pairs; p++)); do
  echo "pair $p of $pairs" >&2
  if ((p % 2)); then run_side A "$p"; run_side B "$p"; else run_side B "$p"; run_side A "$p"; fi
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg 2> /dev/null || echo "?")

python3 "$here/compare_summary.py" "$tsv" --old "${old:0:12}" --new "${new:0:12}" \
  --machine "$(nproc) cores, load average $load_before before and $load_after after, $(date -u +%Y-%m-%dT%H:%MZ)"
if [[ $keep -eq 1 ]]; then echo "kept: $work" >&2; fi
