#!/usr/bin/env bash
# Every test: formatting, the Rust suites of all crates, then the
# Python suites that load the packaged FMUs with fmpy and read a landing's
# Rerun recording with the rerun SDK.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export CARGO_TERM_COLOR=never

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== build the FMUs"
cargo xtask fmu
echo "== cargo test"
cargo test --workspace --quiet
echo "== pytest"
.venv/bin/python -m pytest tests/python -q
