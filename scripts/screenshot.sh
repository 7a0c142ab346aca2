#!/usr/bin/env bash
# Headless screenshot of a recording, as committed in docs/landing-wet.png:
#   scripts/screenshot.sh [FILE.rrd] [OUT.png]
# Needs Debian's mesa-vulkan-drivers (software Vulkan) and the rerun CLI of
# the pinned rerun-sdk (scripts/setup.sh installs both). The viewer's port is
# bound to loopback.
set -euo pipefail
cd "$(dirname "$0")/.."
rrd=${1:-out/landing.rrd}
png=${2:-docs/landing-wet.png}
scripts/setup.sh
.venv/bin/rerun analytics disable >/dev/null 2>&1 || true
.venv/bin/rerun "$rrd" --headless --window-size 1600x900 --screenshot-to "$png" --bind 127.0.0.1
echo "screenshot written to $png"
