#!/usr/bin/env bash
# Installs the Debian packages arches needs, if any is missing (run as root on a
# fresh Debian 12 machine; a no-op when everything is present).
set -euo pipefail
PACKAGES=(cmake g++ make libbox2d-dev libcli11-dev nlohmann-json3-dev libgtest-dev
          libbenchmark-dev python3 python3-numpy python3-matplotlib python3-pytest)
# The viewer (apps/viewer) and its headless screenshot test: GLFW, Dear ImGui (+stb), OpenGL, Xvfb.
PACKAGES+=(pkg-config libglfw3-dev libimgui-dev libstb-dev libgl-dev libglx-mesa0 libgl1-mesa-dri xvfb xauth)
# The MPI launcher (apps/arches_mpi) and its `mpirun -n 2` test: Open MPI.
PACKAGES+=(libopenmpi-dev openmpi-bin)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install_deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps: error: missing Debian packages (${missing[*]}) and not root; run: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
