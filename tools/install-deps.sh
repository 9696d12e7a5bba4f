#!/usr/bin/env bash
# Installs every Debian 12 package VELOS needs to build, test and run, and the web page's npm packages
# (npm ci in client/web, from its lock file). Idempotent: packages already
# present are skipped, and apt is not touched at all when nothing is missing. Run as root (no sudo).
set -euo pipefail

packages=(
  # toolchain
  g++ cmake make ninja-build pkg-config git ccache clang libclang-rt-14-dev
  # numerics, geometry, navigation
  libeigen3-dev libassimp-dev zlib1g-dev librecast-dev
  # DDS
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # off-screen rendering, images, video
  libosmesa6-dev libpng-dev ffmpeg libfreetype-dev fonts-dejavu-core
  # parsing, CLI, logging, storage
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libsqlite3-dev sqlite3
  # plots of the reports (PNG through cairo, SVG)
  gnuplot-nox
  # velos-gateway: HTTP + WebSocket (Boost.Beast, header-only) and TLS
  libboost-dev libssl-dev openssl
  # tests and benchmarks; the browser tests drive Debian's Chromium headless
  libgtest-dev libgmock-dev libbenchmark-dev chromium
  # batches on a cluster: the Slurm test starts its own single-node Slurm (docs/slurm.md)
  slurmctld slurmd slurm-client munge
)
# The web page is built with Node.js and npm: Debian's, unless this machine has them already.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
else
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
    exit 2
  fi
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The page's npm packages, exactly as the lock file pins them; again only when the lock changed.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/client/web"
stamp="$web/node_modules/.velos-lock"
if [ ! -f "$stamp" ] || ! cmp -s "$web/package-lock.json" "$stamp"; then
  echo "install-deps: npm ci in client/web" >&2
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$web/package-lock.json" "$stamp"
else
  echo "install-deps: client/web/node_modules matches its lock file" >&2
fi
