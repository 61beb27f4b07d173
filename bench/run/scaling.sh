#!/usr/bin/env bash
# The scaling table of docs/performance.md: walks of 2 to 512 steps (one figure) and 2 to 8
# figures of 8 steps on 1 and 2 threads, each `labansim run` with its default outputs as a
# child process (build/run_bench's BM_Scaling, median of REPETITIONS), as a Markdown table.
#   bench/run/scaling.sh [BUILD_DIR] [REPETITIONS]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
reps=${2:-3}
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$build/run_bench" --benchmark_filter='^BM_Scaling' --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_format=json >"$json"
node - "$json" <<'JS'
const r = JSON.parse(require('fs').readFileSync(process.argv[2], 'utf8'));
const rows = r.benchmarks.filter((b) => b.aggregate_name === 'median');
console.log('| steps | figures | threads | frames | wall s | CPU s | peak RSS MiB | outputs MB | wall ms per frame |');
console.log('|---|---|---|---|---|---|---|---|---|');
for (const b of rows) {
  const wall = b.real_time / 1000;  // ms
  console.log(`| ${b.steps} | ${b.figures} | ${b.threads} | ${b.frames} | ${wall.toFixed(3)} | ` +
              `${b.cpu_s.toFixed(3)} | ${b.peak_MiB.toFixed(1)} | ${b.output_MB.toFixed(2)} | ` +
              `${(b.real_time / b.frames).toFixed(4)} |`);
}
JS
