#!/usr/bin/env bash
# Lints every crate and target with warnings as errors (kept out of the test
# command so CI does not pay for a second full check build).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
