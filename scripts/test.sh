#!/usr/bin/env bash
# The test suite, from a fresh clone: sets up .venv, installs, runs pytest on one worker per CPU
# (pytest-xdist; how the tests are grouped and ordered: tests/conftest.py).  Arguments go to
# pytest after these, so `bash scripts/test.sh -n 0` runs it serially, `-n 1` on one worker.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/python -m pytest -n auto --dist loadgroup "$@"
