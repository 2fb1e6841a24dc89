#!/usr/bin/env bash
# Cross-builds plugtherm for the Raspberry Pi Zero / Zero W / Pi 1 (ARMv6, Debian armel) into
# build-armel/: plugtherm-edge, plugtherm-dash, the core unit tests (plugtherm-unit-tests), the
# cross-architecture checks (plugtherm-crossarch) and
# the learning benchmarks (plugtherm-learning-bench).
#   scripts/build-pi.sh              host tools (apt-get, once), the armel sysroot (once), the build
#   scripts/build-pi.sh --sysroot    only the host tools and the sysroot
# The sysroot is .cache/armel/sysroot: Debian armel packages fetched with a private apt
# configuration (the machine's own apt sources, architecture armel; the host's dpkg is left
# alone) and unpacked with dpkg -x. Then scripts/test-pi.sh runs the tests under qemu and
# scripts/package-pi.sh makes dist/plugtherm-edge_<version>_armel.deb. See DESIGN.md section 7.
# Environment: BUILD_DIR (build-armel), PLUGTHERM_ARMEL_CACHE (.cache/armel), CMAKE_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
CACHE=${PLUGTHERM_ARMEL_CACHE:-$ROOT/.cache/armel}
SYSROOT=$CACHE/sysroot
BUILD_DIR=${BUILD_DIR:-build-armel}
NICE=(nice -n 19)

# mmdebstrap and lintian: scripts/test-deb-pi.sh's armel root and package checks; mmdebstrap
# needs arch-test for a foreign architecture ("install arch-test for foreign architecture support").
HOST_PACKAGES=(g++-arm-linux-gnueabi binutils-arm-linux-gnueabi qemu-user-static dpkg-dev
  cmake ninja-build pkg-config fastddsgen mmdebstrap arch-test lintian)
# Asked for by name; apt adds their dependencies (libc6, libstdc++6, libssl3, libtinyxml2-9,
# libfoonathan-memory0.7.2, libasio-dev, libtinfo6 ...). The C and C++ headers and crt files come
# from the cross compiler's own packages (libc6-dev-armel-cross, libstdc++-12-dev-armel-cross).
SYSROOT_PACKAGES=(libfastrtps-dev libfastcdr-dev libsqlite3-dev libeigen3-dev libfmt-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libgtest-dev zlib1g-dev libncurses-dev
  libbenchmark-dev libstdc++6 libmosquitto-dev)

install_host_tools() {
  local missing=() p
  for p in "${HOST_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  local sudo=""
  [[ $(id -u) -eq 0 ]] || sudo=sudo
  echo "build-pi: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo "${NICE[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

make_sysroot() {
  local stamp_want
  stamp_want=$(printf '%s\n' "v2" "${SYSROOT_PACKAGES[@]}" | sha256sum | cut -c1-16)
  if [[ -f $SYSROOT/.plugtherm-sysroot && $(cat "$SYSROOT/.plugtherm-sysroot") == "$stamp_want" ]]; then
    echo "build-pi: sysroot $SYSROOT is ready"
    return 0
  fi
  echo "build-pi: making the armel sysroot in $SYSROOT"
  local apt_dir=$CACHE/apt
  mkdir -p "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial"
  : > "$apt_dir/state/status"   # nothing installed: apt resolves every dependency
  # The sources are the machine's own (/etc/apt/sources.list and sources.list.d/*.sources):
  # no mirror is named here.
  local apt_opts=(-o APT::Architecture=armel -o APT::Architectures::=armel
    -o Dir::State="$apt_dir/state" -o Dir::State::status="$apt_dir/state/status"
    -o Dir::Cache="$apt_dir/cache" -o Debug::NoLocking=1 -o APT::Install-Recommends=0
    -o APT::Sandbox::User="$(id -un)" -o Acquire::Languages=none -qq)
  "${NICE[@]}" apt-get "${apt_opts[@]}" update
  local plan
  plan=$(apt-get "${apt_opts[@]}" install -s "${SYSROOT_PACKAGES[@]/%/:armel}" | awk '/^Inst /{print $2, substr($3, 2)}')
  [[ -n $plan ]] || { echo "build-pi: apt resolved no armel package" >&2; exit 1; }
  "${NICE[@]}" apt-get "${apt_opts[@]}" install -y -d "${SYSROOT_PACKAGES[@]/%/:armel}"
  rm -rf "$SYSROOT.new"
  mkdir -p "$SYSROOT.new"
  local name version deb
  while read -r name version; do
    name=${name%:armel}
    deb=$(ls "$apt_dir/cache/archives/${name}_${version//:/%3a}_"*.deb)
    dpkg -x "$deb" "$SYSROOT.new"
  done <<< "$plan"
  echo "$plan" > "$SYSROOT.new/.plugtherm-packages"
  # Absolute symbolic links (libfoo.so -> /lib/...) would point into the host: make them relative.
  local link target
  while IFS= read -r -d '' link; do
    target=$(readlink "$link")
    ln -sfn "$(realpath -m --relative-to="$(dirname "$link")" "$SYSROOT.new$target")" "$link"
  done < <(find "$SYSROOT.new" -type l -lname '/*' -print0)
  # Debian's CMake package files name absolute paths (IMPORTED_LOCATION "/usr/lib/..."): put them
  # below the sysroot that CMake is given.
  find "$SYSROOT.new/usr/lib/arm-linux-gnueabi/cmake" "$SYSROOT.new/usr/share" -name '*.cmake' -print0 |
    xargs -0 sed -i -E 's#"/(usr|lib)/#"${CMAKE_SYSROOT}/\1/#g'
  rm -rf "$SYSROOT.new"/usr/share/{doc,man,info,locale,lintian,bug}
  echo "$stamp_want" > "$SYSROOT.new/.plugtherm-sysroot"
  rm -rf "$SYSROOT"
  mv "$SYSROOT.new" "$SYSROOT"
  echo "build-pi: sysroot $(du -sh "$SYSROOT" | cut -f1), $(wc -l < "$SYSROOT/.plugtherm-packages") packages"
}

install_host_tools
make_sysroot
[[ ${1:-} == --sysroot ]] && exit 0

mkdir -p "$BUILD_DIR"
"${NICE[@]}" cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$ROOT/deploy/pi/armel-toolchain.cmake" -DPLUGTHERM_ARMEL_SYSROOT="$SYSROOT" \
  -DPLUGTHERM_BUILD_TESTS=ON -DPLUGTHERM_BUILD_BENCH=ON ${CMAKE_ARGS:-} > "$BUILD_DIR/configure.log" ||
  { cat "$BUILD_DIR/configure.log"; exit 1; }
"${NICE[@]}" cmake --build "$BUILD_DIR" --target plugtherm-edge plugtherm-dash plugtherm-unit-tests plugtherm-crossarch \
  plugtherm-learning-bench

# The edge agent must not carry the simulator (zone_sim/: plugtherm::zone, ::thermal, ::sim ...).
if arm-linux-gnueabi-nm -C "$BUILD_DIR/bin/plugtherm-edge" |
    grep -E -q ' plugtherm::(zone|thermal|solar|weather|building|experiment|sim_cli|distributed|controllers|toy)::'; then
  echo "build-pi: plugtherm-edge links simulator code" >&2
  exit 1
fi
for b in plugtherm-edge plugtherm-dash plugtherm-unit-tests; do
  echo "build-pi: $BUILD_DIR/bin/$b: $(du -k "$BUILD_DIR/bin/$b" | cut -f1) KiB," \
    "$(arm-linux-gnueabi-readelf -A "$BUILD_DIR/bin/$b" | awk '/Tag_CPU_arch:|Tag_FP_arch:/ {printf "%s ", $2}')"
done
echo "build-pi: done; scripts/test-pi.sh runs the tests under qemu-arm-static -cpu arm1176"
