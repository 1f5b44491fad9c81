#!/usr/bin/env bash
# ctest python.install: `cmake --install` into a temporary prefix, then import swarmforage from
# there, in another directory with no build tree on the path, and run one run.
# Usage: installed.sh CMAKE BUILD_DIR PYTHON
set -euo pipefail
cmake=$1 build=$2 python=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$cmake" --install "$build" --prefix "$dir/prefix" > /dev/null
package=$(find "$dir/prefix" -type d -name swarmforage -path '*-packages/*' | head -n 1)
[ -n "$package" ] || { echo "installed.sh: no swarmforage package under the prefix" >&2; exit 1; }
cd "$dir"
PYTHONPATH="${package%/swarmforage}" "$python" -c '
import sys
import swarmforage as sf
assert sf.__file__.startswith(sys.argv[1]), sf.__file__
r = sf.run(seed=7)
assert r.collected == 48, r
print("installed:", sf.__file__, r)
' "$dir/prefix"
