#!/usr/bin/env bash
# Installs every Debian 12 package stride builds, tests and runs with. Idempotent and
# non-interactive: packages already present are left alone, and apt is not touched at all when
# nothing is missing. Run as root or as a user with sudo.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev
  # libraries (every one a Debian 12 package; nothing is vendored)
  libeigen3-dev            # all linear algebra
  flatbuffers-compiler libflatbuffers-dev  # flatc, streams, JSON
  libpcl-dev               # point-cloud preprocessing, PCD files
  libopencv-dev            # inpainting, image I/O, pictures of maps
  zlib1g-dev               # PNG bytes of map pictures (lib/map; also pulled by libpng-dev)
  libzstd-dev              # compressed records (lib/io)
  libpng-dev               # heightmap images (lib/sim)
  libnlopt-dev libnlopt-cxx-dev            # SLSQP reference solver, QP cross-checks
  libbullet-dev            # Bullet 3.24, float64 build used (bullet-float64.pc)
  liburdfdom-dev           # URDF parsing
  libyaml-cpp-dev          # configs and scenarios
  libcli11-dev             # flags
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  # tools around the streams
  parallel gnuplot-nox jq man-db groff-base python3
  # sweeps over ssh hosts, shown by tests/tools/sweep_ssh.sh with a private sshd on a spare
  # port (on a systemd machine the package also enables the system's ssh service:
  # `systemctl disable --now ssh` if that is not wanted)
  openssh-server
  # looking at a run (issue 19): MCAP chunks, the Python reader, frames view, its browser test
  liblz4-dev               # frames mcap: lz4-compressed chunks (zstd: libzstd-dev above)
  python3-flatbuffers python3-numpy python3-zstandard  # lib/python/stride (Debian's python3)
  python3-matplotlib       # examples/python: the thesis' figures from Python
  libjs-three              # frames view: three.js r111, inlined into the page
  chromium                 # the frames view test (headless, driven by playwright-core)
)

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

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
