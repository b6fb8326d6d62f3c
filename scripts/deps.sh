#!/usr/bin/env bash
# Installs the Debian packages Stuntman needs, when any is missing (Debian bookworm).
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config ccache
  libeigen3-dev libyaml-cpp-dev libtinygltf-dev nlohmann-json3-dev libstb-dev catch2
  libglfw3-dev libosmesa6-dev libgl-dev libegl-dev libglm-dev libimgui-dev
  libfcl-dev liburdfdom-dev libtinyxml2-dev libbenchmark-dev
  libdart-dev libdart-external-ikfast-dev libdart-utils-urdf-dev libbullet-dev
  xvfb xauth ffmpeg
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "stuntman: installing missing Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
