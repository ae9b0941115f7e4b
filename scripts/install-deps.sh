#!/usr/bin/env bash
# Installs the Debian packages fdibench needs, and only those that are missing.
# Idempotent and silent when nothing is missing; `make run` and `make test` call it first.
#
#   scripts/install-deps.sh [fuzz]
#
# With `fuzz` (make fuzz), also clang and libFuzzer: the fuzz targets' compiler, which nothing else
# needs.
set -euo pipefail

# What the code uses, Boost (header-only: Boost.Random's Sobol' generator is a test oracle) and
# python3 with matplotlib for the plot scripts (analysis/plots/*.py, fdibench plot).
packages=(
  build-essential cmake ninja-build
  libeigen3-dev libsundials-dev libyaml-cpp-dev
  libgtest-dev libcli11-dev libbenchmark-dev
  nlohmann-json3-dev libfmt-dev
  libsqlite3-dev libtbb-dev libboost-dev
  python3 python3-matplotlib
)
case "${1:-}" in
  "") ;;
  # libclang-rt-14-dev holds the sanitizer and fuzzer runtimes: clang-14 only recommends it, and
  # recommends are not installed here.
  fuzz) packages+=(clang-14 libclang-rt-14-dev libfuzzer-14-dev) ;;
  *) echo "install-deps: unknown component '$1' (expected: fuzz, or nothing)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
