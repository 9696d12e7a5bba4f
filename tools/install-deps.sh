#!/usr/bin/env bash
# Installs every Debian 12 package VELOS needs to build, test and run. Idempotent: packages already
# present are skipped, and apt is not touched at all when nothing is missing. Run as root (no sudo).
set -euo pipefail

packages=(
  # toolchain
  g++ cmake make ninja-build pkg-config git ccache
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
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
  exit 2
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
