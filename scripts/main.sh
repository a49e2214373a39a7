#!/usr/bin/env bash
# The main job, from a fresh clone: sets up .venv, installs, then derives and checks the model,
# generates the code for the shipped spacecraft and flies the Hubble maneuver (report in reports/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/flexmex run "$@"
