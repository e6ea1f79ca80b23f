#!/usr/bin/env bash
# Fuzzes the workflow loader with libFuzzer for FUZZ_SECONDS (default 180):
# installs clang and its sanitizer runtime if missing, builds the project with
# ASan + UBSan in FUZZ_BUILD (default build-fuzz/), seeds the corpus with the
# shipped workflows and the bad-input corpus, and fails on any crash,
# sanitizer report, uncaught exception or hang (an input taking over 10 s).
#   tests/fuzz/run_fuzz.sh            (or: ctest --test-dir build -L slow -R fuzz)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FUZZ_BUILD:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-180}"

missing=()
for package in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ "${#missing[@]}" -gt 0 ]; then
  as_root=""
  [ "$(id -u)" -eq 0 ] || as_root="sudo"
  $as_root apt-get update -q
  DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBEDLOAD_FUZZ=ON \
  -DBEDLOAD_BUILD_TESTS=OFF -DBEDLOAD_WARNINGS_AS_ERRORS=OFF > "$build/configure.log"
cmake --build "$build" -j "$(nproc)" > "$build/build.log"

corpus="$build/fuzz_corpus"
mkdir -p "$corpus"
cp "$root"/workflows/*.yaml "$root"/tests/workflows/invalid/*.yaml "$corpus/"
export BEDLOAD_FUZZ_WORKFLOWS="$root/workflows"
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd "$build"
./bin/fuzz_workflow_loader "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -dict="$root/tests/fuzz/workflow.dict" -print_final_stats=1 2>&1 | tail -n 25
echo "fuzz: no crash, no sanitizer report, no hang in $seconds s"
