#!/usr/bin/env bash
# The GPU check, one short run on a machine with a CUDA GPU (bench/gpu/gpu_bench.py):
# pgagen verify of the CUDA, GLSL and WGSL forms there, then the batch kernels of
# generated/pga3d timed against cupy's dense A @ X + t and the copy bandwidth, as JSON rows.
#   bash bench/gpu/run.sh [--dry-run] [--n N] [--reps R]
# A missing tool is one "skipped" row; --dry-run needs no GPU.
set -uo pipefail
cd "$(dirname "$0")/../.."
PY=.venv/bin/python
[ -x "$PY" ] || PY="$(command -v python3 || true)"
if [ -z "$PY" ]; then
  echo '{"row": "gpu", "skipped": "no Python (run bash .ci/install)"}'
  exit 0
fi
exec "$PY" bench/gpu/gpu_bench.py "$@"
