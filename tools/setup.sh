#!/usr/bin/env bash
# Installs the Debian packages gc2cl needs to build, test and run on PoCL. Idempotent: installs only
# what is missing, so it is cheap to call at the start of every top-level command. (python3-pyopencl:
# tools/eval-corpus builds every translated .cl of a corpus with it; libboost-dev: Boost.Compute for
# the Thrust-utility emulation; libcli11-dev: the gc2cl command line's parser.)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libre2-dev libyaml-cpp-dev nlohmann-json3-dev catch2 libcli11-dev
  ocl-icd-opencl-dev opencl-headers pocl-opencl-icd clinfo
  clang libclang-rt-14-dev
  python3 python3-pyopencl python3-yaml patch patchutils gnuplot-nox chromium valgrind
  libclblast-dev libclfft-dev liblapacke-dev libfftw3-dev libvkfft-dev
  libboost-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# Node.js and npm (the SARIF schema test's validator) may come from another packaging of Node
# that conflicts with Debian's npm package: ask for them only when the commands are missing.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
