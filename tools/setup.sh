#!/usr/bin/env bash
# Installs every Debian bookworm package concord needs and makes serial OpenBLAS the system BLAS.
# Idempotent: packages already present are left alone. As root it installs; otherwise it prints the
# exact apt-get line to run. Usage: tools/setup.sh [--check]   (--check: report only, install nothing)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev default-jdk-headless libjchart2d-java
  default-jre
  coinor-libipopt-dev libmumps-seq-dev libmumps-headers-dev libopenblas0-serial
  liburdfdom-dev
  libmujoco-dev libqhull-dev libgl-dev libglfw3-dev libmujoco-samples
  libsuitesparse-dev
  libyaml-cpp-dev
  libgtest-dev libbenchmark-dev
  clang-format python3-matplotlib python3-numpy xvfb x11-apps iproute2 procps nftables util-linux
)

if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n 2,4p "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [[ ${#missing[@]} -gt 0 ]]; then
  if [[ "${1:-}" == "--check" || $(id -u) -ne 0 ]]; then
    echo "concord setup: missing Debian packages. Run as root:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
  echo "concord setup: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# MUMPS inside Ipopt is about 2x faster with OpenBLAS than with the reference BLAS Debian installs by
# default. This changes the machine's BLAS for every program (see README).
arch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
openblas="/usr/lib/$arch/openblas-serial/libblas.so.3"
openlapack="/usr/lib/$arch/openblas-serial/liblapack.so.3"
if [[ -e "$openblas" && $(id -u) -eq 0 ]]; then
  update-alternatives --set "libblas.so.3-$arch" "$openblas" >/dev/null
  [[ -e "$openlapack" ]] && update-alternatives --set "liblapack.so.3-$arch" "$openlapack" >/dev/null
fi
current=$(readlink -f "/usr/lib/$arch/libblas.so.3" || true)
case "$current" in
  *openblas*) echo "concord setup: BLAS is OpenBLAS ($current)" ;;
  *) echo "concord setup: warning: BLAS is $current, not OpenBLAS; Ipopt will be slower" >&2 ;;
esac
echo "concord setup: all packages present"
