#!/usr/bin/env bash
# scripts/deps.sh [runtime|dev]: installs the Debian packages swarmforage needs, only the
# missing ones (idempotent).
#   runtime  build and run `swarmforage` and its `report` (make demo)
#   dev      runtime + tests, sanitizers, fuzzing, MPI, benchmarks, browser tests, the .deb
#            (make build, make test; the default)
# Installed packages are never upgraded on their own account (--no-upgrade); apt still
# upgrades a library when a new package needs a newer version of it, and says so. apt's
# output goes to the log ($SF_DEPS_LOG, default build/deps.log); the console gets one line.
set -euo pipefail
cd "$(dirname "$0")/.."
level=${1:-dev}
runtime=(
  g++ make cmake ninja-build pkg-config
  libtomlplusplus-dev libcli11-dev libfmt-dev libsqlite3-dev libcairo2-dev libpugixml-dev
  libpng-dev
  python3 python3-numpy python3-scipy python3-pandas python3-matplotlib
)
dev=(
  build-essential dpkg-dev git clang clang-format libclang-rt-14-dev sqlite3 libpugixml-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-dev python3-pytest
  chromium
)
case $level in
  runtime) packages=("${runtime[@]}") ;;
  dev) packages=("${runtime[@]}" "${dev[@]}") ;;
  *) echo "usage: scripts/deps.sh [runtime|dev]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js + npm drive the browser test; the machine image may ship them outside apt.
[ "$level" = dev ] && ! command -v npm >/dev/null 2>&1 && missing+=(nodejs npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps ($level): all ${#packages[@]} packages present"
  exit 0
fi
log=${SF_DEPS_LOG:-build/deps.log}
mkdir -p "$(dirname "$log")"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
start=$SECONDS
echo "== scripts/deps.sh $level: $(date -u +%FT%TZ): ${missing[*]}" >> "$log"
if ! { $SUDO apt-get update && $SUDO apt-get install -y --no-upgrade --no-install-recommends \
         "${missing[@]}"; } >> "$log" 2>&1; then
  echo "deps ($level): apt-get failed; the end of $log:" >&2
  tail -n 15 "$log" >&2
  exit 1
fi
counts=$(grep -E '^[0-9]+ upgraded, [0-9]+ newly installed' "$log" | tail -n 1)
new=$(echo "$counts" | sed -E 's/.* ([0-9]+) newly installed.*/\1/')
upgraded=$(echo "$counts" | sed -E 's/^([0-9]+) upgraded.*/\1/')
note=""
[ "${upgraded:-0}" != 0 ] && note=", $upgraded upgraded because a new package needs them"
echo "deps ($level): ${#missing[@]} requested, ${new:-?} packages installed$note ($((SECONDS - start)) s; log: $log)"
