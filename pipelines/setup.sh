#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages, as root), then configures and
# builds everything into build/. Used by both commands of the README.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libprotobuf-dev
          protobuf-compiler libcli11-dev libgtest-dev libbenchmark-dev
          python3 clang-format slurmctld slurmd slurm-client)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" ||
    { "${sudo_cmd[@]}" apt-get update -qq && "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"; }
fi

# Every core: the build is CPU-bound (ORC_JOBS=N to leave some for others).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "${ORC_JOBS:-$(nproc)}"
