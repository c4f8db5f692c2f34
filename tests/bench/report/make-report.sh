#!/usr/bin/env bash
# Rebuilds docs/benchmarks.md and docs/images/bench-*.png from scratch: configures a Release
# build, builds tumble_bench with every peer engine that is installed, runs the full sweep and
# the scaling study into CSV, plots with gnuplot and writes the report, with the CSV files it
# was made from copied to docs/benchmarks/ to be committed beside it.
#
#   tests/bench/report/make-report.sh [tumble_bench options, e.g. --quick]
#
# TUMBLE_BENCH_BUILD picks the build folder (default build/bench-report); JOBS the build's
# parallelism (default 2).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
build=${TUMBLE_BENCH_BUILD:-$root/build/bench-report}
results=$build/bench-results

# The peers and the plotting tools come from Debian's packages; install what is missing.
peers="libbullet-dev libode-dev libmujoco-dev gnuplot-nox python3"
missing=$(for p in $peers; do dpkg -s "$p" > /dev/null 2>&1 || echo "$p"; done)
if [ -n "$missing" ]; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
  else
    echo "make-report.sh: missing packages (install them, or run as root): $missing" >&2
  fi
fi
command -v gnuplot > /dev/null || { echo "make-report.sh: gnuplot is missing (apt-get install gnuplot-nox)" >&2; exit 1; }
command -v python3 > /dev/null || { echo "make-report.sh: python3 is missing" >&2; exit 1; }
# Before the long run: a failed run must reach the page as its status, never as a number.
python3 "$root/tests/bench/report/test_report.py" -q

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTUMBLE_BUILD_DEMOS=OFF
cmake --build "$build" --target tumble_bench -j"${JOBS:-2}"

rm -rf "$results"
mkdir -p "$results"
# Timings are only as quiet as the machine: the report quotes the load the run started under.
cut -d' ' -f1-3 /proc/loadavg > "$results/load-before.txt" 2> /dev/null || true
start=$(date +%s)
"$build/tests/bench/tumble_bench" --scaling --csv "$results/bench.csv" "$@" 2> "$results/bench.log" || {
  tail -20 "$results/bench.log" >&2
  exit 1
}
end=$(date +%s)

python3 "$root/tests/bench/report/make_report.py" --results "$results" --build "$build" \
  --root "$root" --runtime "$((end - start))" --args="$*"
echo "make-report.sh: wrote $root/docs/benchmarks.md and docs/benchmarks/*.csv ($((end - start)) s of benchmarks)"
