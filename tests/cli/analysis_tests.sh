#!/usr/bin/env bash
# The analysis package's tests (tests/analysis) with Debian's Python: pytest when installed
# (python3-pytest), otherwise unittest.
# Usage: analysis_tests.sh SWARMFORAGE_BINARY REPO_ROOT
set -euo pipefail
cd "$2"
if /usr/bin/python3 -c "import pytest" 2>/dev/null; then
  exec /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/analysis
fi
exec /usr/bin/python3 -m unittest discover -s tests/analysis
