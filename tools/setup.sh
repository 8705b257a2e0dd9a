#!/usr/bin/env bash
# Installs every Debian bookworm package concord needs and makes serial OpenBLAS the system BLAS.
# Idempotent: packages already present are left alone. As root it installs; otherwise it prints the
# exact apt-get line to run. Usage: tools/setup.sh [--check]   (--check: report only, install nothing)
# Then fetches the algorithm-level headers of the installed Ipopt (the lean Ipopt call, docs/ocp.md)
# from Debian's source package of that version into $CONCORD_IPOPT_SOURCE_DIR (default
# ~/.cache/concord/ipopt-<Debian source version>), outside git; without them the build takes the
# stock Ipopt path and says so. CONCORD_IPOPT_FETCH=0 skips the fetch.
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

# The algorithm-level headers of exactly the installed Ipopt (IpIpoptAlg.hpp, IpAlgBuilder.hpp, ...),
# which coinor-libipopt-dev does not install: from Debian's source package of the installed
# version, through `apt-get source` with a private sources list, package lists and cache (the
# machine's apt configuration and lists stay untouched), verified by apt against the signed
# Release file. Only the headers are kept; nothing of it is committed. A failure (no network, no
# such source version) is a warning: CMake then builds the stock Ipopt path.
fetch_ipopt_headers() {
  local version upstream dest tmp codename mirror
  version=$(dpkg-query -W -f='${source:Version}' coinor-libipopt1v5 2>/dev/null || true)
  if [[ -z "$version" ]]; then
    echo "concord setup: warning: coinor-libipopt1v5 is not installed: no Ipopt headers fetched" >&2
    return 0
  fi
  upstream=${version%%-*}
  upstream=${upstream#*:}
  dest=${CONCORD_IPOPT_SOURCE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/concord/ipopt-$version}
  if [[ -f "$dest/include/IpIpoptAlg.hpp" && "$(cat "$dest/debian_version" 2>/dev/null)" == "$version" ]]; then
    echo "concord setup: Ipopt $version algorithm headers present ($dest)"
    return 0
  fi
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
  mirror=${CONCORD_DEBIAN_MIRROR:-http://deb.debian.org/debian}
  tmp=$(mktemp -d)
  mkdir -p "$tmp/lists/partial" "$tmp/cache/archives/partial" "$tmp/src"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $mirror $codename main" \
    >"$tmp/sources.list"
  local apt=(apt-get -q -o Dir::Etc::sourcelist="$tmp/sources.list" -o Dir::Etc::sourceparts=-
             -o Dir::State::Lists="$tmp/lists" -o Dir::Cache="$tmp/cache")
  # The private directories belong to whoever runs this: as root, apt's download sandbox user
  # could not write into them.
  [[ $(id -u) -eq 0 ]] && apt+=(-o APT::Sandbox::User=root)
  echo "concord setup: fetching the headers of Ipopt $version (Debian source package coinor-ipopt)"
  if "${apt[@]}" update >"$tmp/log" 2>&1 &&
     (cd "$tmp/src" && "${apt[@]}" source "coinor-ipopt=$version") >>"$tmp/log" 2>&1 &&
     [[ -f "$tmp/src/coinor-ipopt-$upstream/Ipopt/src/Algorithm/IpIpoptAlg.hpp" ]]; then
    local src="$tmp/src/coinor-ipopt-$upstream/Ipopt/src" installed f
    # Only the headers Debian does not install: an installed one (IpoptConfig.h above all, which
    # the build configured) must be found where the package put it, also when a fetched header
    # includes it by a quoted name.
    installed=$(pkg-config --variable=includedir ipopt 2>/dev/null || true)
    [[ -f "$installed/IpIpoptApplication.hpp" ]] || installed=$installed/coin
    [[ -f "$installed/IpIpoptApplication.hpp" ]] || installed=/usr/include/coin
    rm -rf "$dest.partial"
    mkdir -p "$dest.partial/include"
    while IFS= read -r f; do
      [[ -e "$installed/$(basename "$f")" ]] || cp "$f" "$dest.partial/include/"
    done < <(find "$src" \( -name '*.hpp' -o -name '*.h' \))
    cp "$src/Common/config_ipopt_default.h" "$dest.partial/"
    cp "$tmp/src/coinor-ipopt-$upstream/LICENSE" "$dest.partial/" 2>/dev/null || true
    echo "$version" >"$dest.partial/debian_version"
    rm -rf "$dest"
    mv "$dest.partial" "$dest"
    echo "concord setup: Ipopt $version algorithm headers in $dest"
  else
    echo "concord setup: warning: could not fetch the Debian source package coinor-ipopt $version" \
         "(see below); the build takes the stock Ipopt path" >&2
    tail -n 5 "$tmp/log" >&2
  fi
  rm -rf "$tmp"
}
if [[ "${1:-}" != "--check" && "${CONCORD_IPOPT_FETCH:-1}" != 0 ]]; then
  fetch_ipopt_headers
fi
