#!/usr/bin/env bash
# Speed of the landing simulator against JSBSim 1.3.3 in the same run:
# installs jsbsim (pinned in tests/python/requirements.txt) into the test
# venv, builds the simulator crate's release `landing_speed` example (no
# Rerun or FMI in it, so the build is short) and prints both timings and
# their ratio.
# Usage: scripts/bench-jsbsim.sh [repeats (5)] [our step rate, Hz] [wheel sub-steps] (default: the scenario's scheme)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo build --release --quiet -p runway-friction-sim --example landing_speed
exe="${CARGO_TARGET_DIR:-target}/release/examples/landing_speed"
.venv/bin/python tests/bench/bench_jsbsim.py "$exe" "${1:-5}" ${2:+"$2"} ${3:+"$3"}
