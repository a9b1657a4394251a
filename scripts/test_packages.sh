#!/usr/bin/env bash
# Builds the Debian packages into dist/ (scripts/package.sh: cpack, lintian) and tests them as a
# user meets them (doc/packaging.md); --no-build tests the packages dist/ already holds.
#   1. every package unpacks (dpkg-deb -x) into one scratch root;
#   2. each package's Depends names the package of every shared library its programs and
#      libraries load (found with ldd inside the root, owners from dpkg -S), and, as root,
#      apt-get install --simulate resolves each package with the packages it names;
#   3. from the root: pcl_frontier_detect gives the build tree's output on a PCD file; an outside
#      CMake project (find_package) and another built with pkg-config compile, link and detect;
#      the Python module imports from the root and finds the tool's frontiers.
# Fatal on the first failure. Works in build-package/package_check (kept, so ccache reuses the
# consumer's objects between runs).
set -euo pipefail
cd "$(dirname "$0")/.."

# Run in a private mount namespace (below): /usr overlaid with the unpacked packages' /usr, so
# Debian's ROS sees the packages as installed, with no CMAKE_PREFIX_PATH or ROS_PACKAGE_PATH.
if [[ ${1:-} == --ros-in-usr ]]; then
  root=$2 work=$3
  mkdir -p "$work/overlay"
  mount -t overlay overlay -o "lowerdir=$root/usr:/usr" /usr
  unset CMAKE_PREFIX_PATH ROS_PACKAGE_PATH LD_LIBRARY_PATH PYTHONPATH
  export PATH=/usr/bin:/bin ROS_HOME=$work/overlay ROS_LOG_DIR=$work/overlay/log
  launched=$(roslaunch --args /pcl_frontier pcl_frontier exploration.launch)
  [[ $launched == *" /usr/lib/pcl_frontier/pcl_frontier_node "* ]] || {
    echo "test_packages: FAILED: roslaunch runs no /usr/lib/pcl_frontier/pcl_frontier_node: $launched" >&2
    exit 1
  }
  export ROS_MASTER_URI=http://localhost:$((20000 + RANDOM % 20000))
  roscore -p "${ROS_MASTER_URI##*:}" >"$work/overlay/roscore.log" 2>&1 &
  core=$!
  /usr/lib/nodelet/nodelet standalone pcl_frontier/FrontierNodelet >"$work/overlay/nodelet.log" 2>&1 &
  nodelet=$!
  # Until the nodelet's library is loaded, the manager fails, or 30 s pass.
  library=
  for _ in $(seq 60); do
    library=$(grep -o '/[^ ]*libpcl_frontier_nodelet.so' "/proc/$nodelet/maps" 2>/dev/null || true)
    [[ -z $library && -d /proc/$nodelet ]] || break
    sleep 0.5
  done
  library=${library%%$'\n'*}
  kill -INT "$nodelet" "$core" 2>/dev/null || true
  wait "$nodelet" "$core" 2>/dev/null || true
  [[ $library == /usr/lib/*/ros/libpcl_frontier_nodelet.so ]] || {
    echo "test_packages: FAILED: nodelet standalone did not load the nodelet from" \
      "/usr/lib/<multiarch>/ros (${library:-not loaded}):" >&2
    cat "$work/overlay/nodelet.log" >&2
    exit 1
  }
  exit 0
fi
if [[ ${1:-} != --no-build ]]; then
  bash scripts/package.sh
fi
source scripts/compiler_cache.sh
shopt -s nullglob
debs=(dist/*.deb)
if ((${#debs[@]} == 0)); then
  echo "test_packages: no packages in dist/; run scripts/package.sh first" >&2
  exit 1
fi
fail() {
  echo "test_packages: FAILED: $*" >&2
  exit 1
}
work=$PWD/build-package/package_check
rm -rf "$work/root" "$work/data" "$work/lists"
mkdir -p "$work/root" "$work/data"
root=$work/root
for deb in "${debs[@]}"; do
  dpkg-deb -x "$deb" "$root"
done
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
libdir=$root/usr/lib/$multiarch
export LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}

# --- 2. Dependencies ---------------------------------------------------------------------------
# The package names of a Depends field, without versions and with alternatives split.
depends_names() {
  dpkg-deb -f "$1" Depends | tr ',|' '\n' | sed 's/(.*//; s/[[:space:]]//g' | grep -v '^$' || true
}
declare -A ours=() # package name -> .deb
mkdir -p "$work/lists"
for deb in "${debs[@]}"; do
  package=$(dpkg-deb -f "$deb" Package)
  ours[$package]=$deb
  dpkg-deb -c "$deb" | awk '{print $6}' >"$work/lists/$package.txt"
  depends_names "$deb" >"$work/lists/$package.depends"
done
# Each ELF file's libraries (NEEDED, not what those load in turn) where the loader finds them,
# LD_LIBRARY_PATH leading to the root: one line "package library" each.
: >"$work/needs.txt"
for package in "${!ours[@]}"; do
  while read -r f; do
    f=$root/${f#./}
    [[ -f $f && ! -L $f && $(file -b "$f") == ELF* ]] || continue
    ldd "$f" >"$work/ldd.txt"
    if grep -q 'not found' "$work/ldd.txt"; then
      fail "$package: ${f#"$root"} needs a library found neither in the root nor the system:
$(grep 'not found' "$work/ldd.txt")"
    fi
    readelf -d "$f" | awk '$2 == "(NEEDED)" {gsub(/[][]/, "", $5); print $5}' >"$work/needed.txt"
    awk -v p="$package" 'NR == FNR {needed[$1]; next} $2 == "=>" && ($1 in needed) {print p, $3}' \
      "$work/needed.txt" "$work/ldd.txt" >>"$work/needs.txt"
  done <"$work/lists/$package.txt"
done
sort -u -o "$work/needs.txt" "$work/needs.txt"
# The Debian package of each system library, by its path or its real path, from one dpkg -S.
declare -A owners=()
awk -v r="$root/" 'index($2, r) != 1 {print $2}' "$work/needs.txt" | sort -u |
  while read -r lib; do echo "$lib" && readlink -f "$lib"; done | sort -u >"$work/system.txt"
while IFS= read -r line; do
  owner=${line%%: *}
  owners[${line##*: }]=${owner%%[:,]*}
done < <(xargs dpkg -S <"$work/system.txt" 2>/dev/null || true)
while read -r package lib; do
  if [[ $lib == "$root"/* ]]; then
    owner=$(grep -lxF ".${lib#"$root"}" "$work"/lists/*.txt) || fail "no package of dist/ holds $lib"
    owner=$(basename "${owner%%$'\n'*}" .txt)
  else
    owner=${owners[$lib]:-${owners[$(readlink -f "$lib")]:-}}
    [[ -n $owner ]] || fail "$package needs $lib, which no Debian package holds"
  fi
  [[ $owner == "$package" ]] && continue
  grep -qxF "$owner" "$work/lists/$package.depends" ||
    fail "$package needs $(basename "$lib") of $owner, which its Depends does not name:" \
      "$(tr '\n' ' ' <"$work/lists/$package.depends")"
done <"$work/needs.txt"
echo "test_packages: each package's Depends names the packages of the libraries it needs"
if [[ $(id -u) -eq 0 ]]; then
  # Each package with the packages of ours it names, so that a missing or misnamed dependency or
  # a version apt cannot satisfy from Debian's archive fails here.
  for package in "${!ours[@]}"; do
    # The package and, transitively, the packages of ours it names.
    closure=" $package "
    queue=("$package")
    while ((${#queue[@]})); do
      current=${queue[0]}
      queue=("${queue[@]:1}")
      while read -r name; do
        if [[ -n ${ours[$name]:-} && $closure != *" $name "* ]]; then
          closure+="$name "
          queue+=("$name")
        fi
      done <"$work/lists/$current.depends"
    done
    set_=()
    for name in $closure; do set_+=("./${ours[$name]}"); done
    apt-get install --simulate -q "${set_[@]}" >"$work/apt.log" 2>&1 ||
      fail "apt-get install --simulate ${set_[*]}:
$(cat "$work/apt.log")"
  done
  apt-get install --simulate -q "${debs[@]/#/./}" >"$work/apt.log" 2>&1 ||
    fail "apt-get install --simulate on all packages:
$(cat "$work/apt.log")"
  echo "test_packages: apt-get install --simulate resolves every package's dependencies"
else
  echo "test_packages: SKIPPED the apt-get install --simulate check: it needs root" \
    "(run as root, as CI does)"
fi

# --- 3. From the root --------------------------------------------------------------------------
# A 2 x 2 m grid at MPD 0.1 m, whose outer rings are the frontier.
pcd=$work/data/grid.pcd
{
  printf 'VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n'
  printf 'WIDTH 400\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 400\nDATA ascii\n'
  awk 'BEGIN { for (i = 0; i < 20; ++i) for (j = 0; j < 20; ++j) printf "%.1f %.1f 0\n", i / 10, j / 10 }'
} >"$pcd"
detect=$root/usr/bin/pcl_frontier_detect
[[ $(ldd "$detect") == *"libpcl_frontier.so.0 => $libdir/"* ]] ||
  fail "the unpacked pcl_frontier_detect does not load the unpacked libpcl_frontier"
"$detect" "$pcd" "$work/data/root.pcd" -scores "$work/data/root_scores.pcd" >/dev/null
build_detect=build-package/tools/pcl_frontier_detect
env -u LD_LIBRARY_PATH "$build_detect" "$pcd" "$work/data/build.pcd" \
  -scores "$work/data/build_scores.pcd" >/dev/null
for output in .pcd _scores.pcd; do
  cmp "$work/data/root$output" "$work/data/build$output" ||
    fail "the unpacked pcl_frontier_detect's output differs from $build_detect's"
done
frontiers=$(awk '$1 == "POINTS" {print $2; exit}' "$work/data/root.pcd")
((frontiers > 0 && frontiers < 400)) || fail "pcl_frontier_detect found $frontiers frontiers of 400"
echo "test_packages: the unpacked pcl_frontier_detect gives the build tree's output" \
  "($frontiers frontiers of 400)"

# find_package(pcl_frontier), with the component sim when it is packaged.
consumer_flags=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$root/usr")
if [[ -n ${ours[libpcl-frontier-sim-dev]:-} ]]; then consumer_flags+=(-DCONSUMER_SIM=ON); fi
cmake -S test/consumer -B "$work/consumer_cmake" "${consumer_flags[@]}" "${cache_flags[@]}" \
  >"$work/consumer_cmake.log" || fail "configuring test/consumer: $(cat "$work/consumer_cmake.log")"
grep -q "pcl_frontier_DIR:PATH=$libdir/cmake/pcl_frontier" "$work/consumer_cmake/CMakeCache.txt" ||
  fail "find_package(pcl_frontier) did not find the unpacked package"
cmake --build "$work/consumer_cmake" -j"$(nproc)" >>"$work/consumer_cmake.log" ||
  fail "building test/consumer: $(cat "$work/consumer_cmake.log")"
"$work/consumer_cmake/consumer"
if [[ -x $work/consumer_cmake/consumer_sim ]]; then "$work/consumer_cmake/consumer_sim"; fi
echo "test_packages: a CMake project found the unpacked package, built and detected"

# pkg-config, from the unpacked .pc file.
export PKG_CONFIG_PATH=$libdir/pkgconfig
pc_flags=$(pkg-config --cflags --libs pcl_frontier)
[[ $pc_flags == *"-I$libdir/pkgconfig/"* ]] || fail "pkg-config did not use the unpacked .pc file"
compiler=(c++)
if command -v ccache >/dev/null 2>&1; then compiler=(ccache c++); fi
# shellcheck disable=SC2086 # pkg-config's flags are words
"${compiler[@]}" -std=c++17 -O2 test/consumer/main.cpp -o "$work/consumer_pkgconfig" $pc_flags
"$work/consumer_pkgconfig"
echo "test_packages: a program built with pkg-config --cflags --libs pcl_frontier detected"

# The Python module, from the root's dist-packages.
site=$root/usr/lib/python3/dist-packages
PYTHONPATH=$site PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 - "$site" "$root" "$frontiers" <<'EOF'
import os
import sys

import numpy
import pcl_frontier

site, root, frontiers = sys.argv[1], sys.argv[2], int(sys.argv[3])
assert os.path.dirname(pcl_frontier.__file__) == site, pcl_frontier.__file__
grid = numpy.array([[i / 10, j / 10, 0.0] for i in range(20) for j in range(20)])
indices, scores = pcl_frontier.detect(grid)
library = [line.split()[-1] for line in open("/proc/self/maps") if "libpcl_frontier.so" in line][0]
assert library.startswith(root), library
assert len(indices) == frontiers, (len(indices), frontiers)
EOF
echo "test_packages: the unpacked Python module imports and finds the tool's $frontiers frontiers"
# The ROS package under /usr, as apt installs it: roslaunch and pluginlib find it without a
# .catkin marker (Debian's catkin always searches /usr, its rospkg /usr/share).
if [[ -z ${ours[ros-pcl-frontier]:-} ]]; then
  echo "test_packages: no ros-pcl-frontier package (ROS was not found): no ROS check"
elif [[ $(id -u) -ne 0 ]] ||
  ! unshare -m mount -t overlay overlay -o "lowerdir=$root/usr:/usr" /usr 2>/dev/null; then
  echo "test_packages: SKIPPED the ROS check under /usr: it needs root, a private mount" \
    "namespace (unshare -m) and overlayfs"
else
  unshare -m bash "$0" --ros-in-usr "$root" "$work"
  echo "test_packages: under /usr, roslaunch runs /usr/lib/pcl_frontier/pcl_frontier_node and" \
    "the nodelet loads from /usr/lib/$multiarch/ros"
fi
echo "test_packages: all checks passed on ${#debs[@]} packages"
