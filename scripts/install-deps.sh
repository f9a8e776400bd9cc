#!/usr/bin/env bash
# Installs the Debian packages cmotion needs to build, test and run.
# Only what is missing is installed; running it again is a no-op.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ca-certificates
  libopencv-dev opencv-data libeigen3-dev libspectra-dev libcgal-dev libgmp-dev libmpfr-dev
  libcli11-dev nlohmann-json3-dev libgif-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3  # tests/cli_test.sh writes PNGs and reads JSON with it
  pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed python3-matplotlib
)
# libav*-dev: H.264 .mp4 output through FFmpeg with x264 at a fast preset
# (io/h264_writer.h). opencv-data: the Haar cascades that find the person in a photo given
# without a mask (segment/photo_person.h). pybind11-dev, python3-dev, python3-numpy: the
# Python module (src/pycmotion); python3-pytest its tests, python3-distributed
# examples/repair_many.py (Dask), python3-matplotlib examples/notebook.py's pictures.

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has no package lists yet; refresh them once per run that needs to install.
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
