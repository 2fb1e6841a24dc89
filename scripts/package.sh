#!/usr/bin/env bash
# Debian packages of plugtherm, made with dpkg-deb into dist/:
#   scripts/package.sh edge      dist/plugtherm-edge_<version>_armel.deb and
#                                dist/plugtherm-common_<version>_armel.deb from build-armel/
#                                (scripts/build-pi.sh first): the Raspberry Pi Zero's packages
#   scripts/package.sh trainer   dist/plugtherm-trainer_<version>_amd64.deb and
#                                dist/plugtherm-common_<version>_amd64.deb from build/
#                                (scripts/setup.sh first)
# plugtherm-common holds what both need (plugtherm-dash, the DDS profiles), so that the edge and
# the trainer packages share no file and can be installed side by side (Multi-Arch: foreign: one
# plugtherm-common of any architecture serves both).
# The version is the CMake project version (top CMakeLists.txt). Depends names Debian 12's
# runtime packages of the libraries the programs load (readelf NEEDED), each with the minimum
# version from that package's shlibs file. /etc/plugtherm/* are conffiles; state lives under
# /var/lib/plugtherm; postinst makes the system user plugtherm and the directories, and does not
# enable or start the service: that is for the user once /etc/plugtherm/edge.toml names the zone.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
WHAT=${1:-edge}
case $WHAT in
  edge) ARCH=armel; BUILD_DIR=${BUILD_DIR:-build-armel}; PROGRAMS=(plugtherm-edge)
        STRIP=arm-linux-gnueabi-strip; UNIT=plugtherm-edge
        HINT="zone_id in /etc/plugtherm/edge.toml, the machine's LAN address in /etc/plugtherm/lan.xml (for 192.0.2.10)" ;;
  trainer) ARCH=amd64; BUILD_DIR=${BUILD_DIR:-build}; PROGRAMS=(plugtherm-trainer)
        STRIP=strip; UNIT=plugtherm-trainer
        HINT="the machine's LAN address in /etc/plugtherm/lan.xml (for 192.0.2.10)" ;;
  *) echo "usage: scripts/package.sh edge|trainer" >&2; exit 2 ;;
esac
PACKAGE=plugtherm-$WHAT
MAINTAINER="plugtherm <plugtherm@localhost>"
CACHE=${PLUGTHERM_ARMEL_CACHE:-$ROOT/.cache/armel}

VERSION=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$BUILD_DIR/CMakeCache.txt" 2>/dev/null || true)
[[ -n $VERSION ]] || { echo "package: no $BUILD_DIR/CMakeCache.txt (build first)" >&2; exit 1; }
for p in "${PROGRAMS[@]}" plugtherm-dash; do
  [[ -x $BUILD_DIR/bin/$p ]] || { echo "package: no $BUILD_DIR/bin/$p (build first)" >&2; exit 1; }
done

# soname -> "package version debfile" for the armel sysroot's packages (made once per sysroot).
armel_index() {
  local index=$CACHE/soname-index
  if [[ ! -f $index || $index -ot $CACHE/sysroot/.plugtherm-packages ]]; then
    local name version deb
    while read -r name version; do
      name=${name%:armel}
      deb=$(ls "$CACHE/apt/cache/archives/${name}_${version//:/%3a}_"*.deb)
      dpkg-deb -c "$deb" | awk '{print $6}' | grep -E '/lib/.*\.so(\.|$)' | xargs -r -n1 basename |
        sed "s|\$| $name $version $deb|"
    done < "$CACHE/sysroot/.plugtherm-packages" > "$index.new"
    mv "$index.new" "$index"
  fi
  echo "$index"
}

# The Depends entry for one soname, e.g. libfastrtps.so.2.9 -> libfastrtps2.9 (>= 2.9.1+ds).
depends_for() {
  local soname=$1 pkg version shlibs lib ver
  if [[ $soname =~ ^(.*)\.so\.(.*)$ ]]; then lib=${BASH_REMATCH[1]}; ver=${BASH_REMATCH[2]}
  elif [[ $soname =~ ^(.*)-([0-9.]+)\.so$ ]]; then lib=${BASH_REMATCH[1]}; ver=${BASH_REMATCH[2]}
  else lib=$soname; ver=""; fi
  if [[ $ARCH == armel ]]; then
    local deb
    read -r _ pkg version deb < <(grep -m1 "^$soname " "$(armel_index)") ||
      { echo "package: no armel package has $soname" >&2; exit 1; }
    shlibs=$(dpkg-deb -I "$deb" shlibs 2>/dev/null || true)
  else
    local path
    path=$(ldconfig -p | awk -v s="$soname" '$1 == s && /x86-64/ {print $NF; exit}')
    [[ -n $path ]] || { echo "package: $soname not found" >&2; exit 1; }
    pkg=$(dpkg -S "$path" 2>/dev/null || dpkg -S "$(readlink -f "$path")") ; pkg=${pkg%%:*}
    version=$(dpkg-query -W -f='${Version}' "$pkg:$ARCH" 2>/dev/null || dpkg-query -W -f='${Version}' "$pkg")
    shlibs=$(cat "/var/lib/dpkg/info/$pkg:$ARCH.shlibs" "/var/lib/dpkg/info/$pkg.shlibs" 2>/dev/null || true)
  fi
  local line
  line=$(awk -v l="$lib" -v v="$ver" '$1 == l && $2 == v && $0 !~ /^udeb:/ {$1 = ""; $2 = ""; sub(/^ +/, ""); print; exit}' <<< "$shlibs")
  # No shlibs line, or one without a version (libstdc++6, libgcc-s1): at least what we built with.
  [[ $line == *"("* ]] || line="$pkg (>= ${version%-*})"
  echo "$line"
}

# Installs the programs stripped into STAGE/usr/bin and sets DEPENDS from the libraries they load.
stage_programs() {
  local stage=$1 p soname; shift
  local needed=() depends=()
  mkdir -p "$stage/DEBIAN" "$stage/usr/bin"
  for p in "$@"; do
    install -m 755 "$BUILD_DIR/bin/$p" "$stage/usr/bin/$p"
    "$STRIP" --strip-unneeded "$stage/usr/bin/$p"
    mapfile -t -O "${#needed[@]}" needed < <(readelf -d "$stage/usr/bin/$p" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
  done
  for soname in $(printf '%s\n' "${needed[@]}" | sort -u); do depends+=("$(depends_for "$soname")"); done
  DEPENDS=$(printf '%s\n' "${depends[@]}" | sort -u | paste -sd, | sed 's/,/, /g')
}

# Builds dist/<package>_<version>_<arch>.deb from STAGE; its conffiles are every file under etc/.
build_deb() {
  local stage=$1 package=$2 out
  # A native package's changelog: this version, built from this commit.
  mkdir -p "$stage/usr/share/doc/$package"
  printf '%s (%s) unstable; urgency=medium\n\n  * Built from plugtherm %s.\n\n -- %s  %s\n' "$package" "$VERSION" \
    "$(git describe --always --dirty 2>/dev/null || echo "$VERSION")" "$MAINTAINER" \
    "$(date -R -d "@$(git log -1 --format=%ct 2>/dev/null || date +%s)")" | gzip -9n > "$stage/usr/share/doc/$package/changelog.gz"
  (cd "$stage" && find etc -type f 2>/dev/null | sort | sed 's|^|/|') > "$stage/DEBIAN/conffiles"
  [[ -s $stage/DEBIAN/conffiles ]] || rm "$stage/DEBIAN/conffiles"
  mkdir -p dist
  out=dist/${package}_${VERSION}_${ARCH}.deb
  dpkg-deb --root-owner-group -Zxz -b "$stage" "$out" > /dev/null
  echo "package: $out ($(du -k "$out" | cut -f1) KiB; installed $(sed -n 's/^Installed-Size: //p' "$stage/DEBIAN/control") KiB)"
}

# plugtherm-common: plugtherm-dash and the DDS profiles.
COMMON_STAGE=$BUILD_DIR/pkg/plugtherm-common
rm -rf "$COMMON_STAGE"
stage_programs "$COMMON_STAGE" plugtherm-dash
mkdir -p "$COMMON_STAGE/etc/plugtherm" "$COMMON_STAGE/usr/share/doc/plugtherm-common"
install -m 644 deploy/dds/*.xml "$COMMON_STAGE/etc/plugtherm/"
# make-pki.sh, for enrolling a Pi with its gateway on both sides (deploy/README.md).
install -m 755 deploy/security/make-pki.sh "$COMMON_STAGE/usr/bin/plugtherm-pki"
cat > "$COMMON_STAGE/usr/share/doc/plugtherm-common/README.Debian" <<DOC
plugtherm-common $VERSION

/etc/plugtherm/*.xml: the Fast DDS profiles (loopback, lan, discovery_client and, for the
trainers, discovery_super_client, tcp_edge, tcp_gateway; conffiles) that plugtherm-edge and
plugtherm-trainer name in their units,
plugtherm-dash, the command-line dashboard: plugtherm-dash list shows the agents and trainers,
and plugtherm-pki (deploy/security/make-pki.sh): the house's DDS-Security files, and a Pi's
enrolment (request on the Pi, sign on the gateway, install on the Pi) and revocation.
DOC
cat > "$COMMON_STAGE/DEBIAN/control" <<CTL
Package: plugtherm-common
Version: $VERSION
Architecture: $ARCH
Multi-Arch: foreign
Maintainer: $MAINTAINER
Section: misc
Priority: optional
Depends: $DEPENDS, openssl
Installed-Size: $(du -sk --exclude=DEBIAN "$COMMON_STAGE" | cut -f1)
Description: plugtherm learning thermostat: DDS profiles and plugtherm-dash
 What plugtherm-edge and plugtherm-trainer share: the Fast DDS XML profiles
 in /etc/plugtherm, plugtherm-dash, which lists, echoes and times
 plugtherm's DDS topics and reads Transitions Books, and plugtherm-pki, which
 makes the house's DDS-Security files and enrols and revokes devices.
CTL
build_deb "$COMMON_STAGE" plugtherm-common
COMMON_OUT=dist/plugtherm-common_${VERSION}_${ARCH}.deb

STAGE=$BUILD_DIR/pkg/$PACKAGE
rm -rf "$STAGE"
stage_programs "$STAGE" "${PROGRAMS[@]}"
mkdir -p "$STAGE/etc/plugtherm" "$STAGE/lib/systemd/system" "$STAGE/usr/share/doc/$PACKAGE"
DEPENDS="$DEPENDS, plugtherm-common (= $VERSION)"

# The unit as deploy/systemd has it, with the package's paths and its own system user.
sed -e 's|/usr/local/bin/|/usr/bin/|' -e 's|^DynamicUser=yes|User=plugtherm\nGroup=plugtherm|' \
  "deploy/systemd/$UNIT.service" > "$STAGE/lib/systemd/system/$UNIT.service"
[[ $WHAT == edge ]] && install -m 644 deploy/config/edge.example.toml "$STAGE/etc/plugtherm/edge.toml"
cat > "$STAGE/usr/share/doc/$PACKAGE/README.Debian" <<DOC
$PACKAGE $VERSION

Configuration: /etc/plugtherm/ (conffiles). Set $HINT,
then: systemctl enable --now $UNIT
State (Transitions Book, model registry): /var/lib/plugtherm/$WHAT, owned by the user plugtherm.
DOC

cat > "$STAGE/DEBIAN/control" <<CTL
Package: $PACKAGE
Version: $VERSION
Architecture: $ARCH
Maintainer: $MAINTAINER
Section: misc
Priority: optional
Depends: $DEPENDS, passwd
Installed-Size: $(du -sk --exclude=DEBIAN "$STAGE" | cut -f1)
Description: plugtherm learning thermostat: $UNIT
 Neural Fitted Q-iteration on a small MLP sets the set-point every 10
 minutes, with ISO 7730 PMV as comfort; its processes talk over DDS (Fast
 DDS). This package holds $UNIT, its systemd unit (not enabled on
 install) and its configuration; plugtherm-common holds the DDS profiles
 and plugtherm-dash.
CTL
cat > "$STAGE/DEBIAN/postinst" <<'SH'
#!/bin/sh
set -e
if [ "$1" = configure ]; then
  if ! getent passwd plugtherm > /dev/null; then
    useradd --system --user-group --home-dir /var/lib/plugtherm --no-create-home \
      --shell /usr/sbin/nologin --comment "plugtherm learning thermostat" plugtherm
  fi
  install -d -m 755 -o plugtherm -g plugtherm /var/lib/plugtherm
  install -d -m 750 -o plugtherm -g plugtherm /var/lib/plugtherm/@WHAT@
  if [ -d /run/systemd/system ]; then systemctl daemon-reload || true; fi
  if [ -z "$2" ]; then
    echo "@UNIT@ is installed but not enabled. Set @HINT@,"
    echo "then: systemctl enable --now @UNIT@"
  elif [ -d /run/systemd/system ] && systemctl -q is-active @UNIT@; then
    systemctl restart @UNIT@ || true
  fi
fi
SH
cat > "$STAGE/DEBIAN/prerm" <<'SH'
#!/bin/sh
set -e
if [ "$1" = remove ]; then
  # stop needs a running systemd; disable only edits links, so it runs whenever systemctl is there.
  if [ -d /run/systemd/system ]; then systemctl stop @UNIT@ || true; fi
  if command -v systemctl > /dev/null; then systemctl disable @UNIT@ || true; fi
fi
SH
cat > "$STAGE/DEBIAN/postrm" <<'SH'
#!/bin/sh
set -e
if [ "$1" = purge ]; then
  rm -rf /var/lib/plugtherm/@WHAT@
  rmdir /var/lib/plugtherm 2> /dev/null || true
fi
if [ -d /run/systemd/system ]; then systemctl daemon-reload || true; fi
SH
sed -i -e "s/@UNIT@/$UNIT/g" -e "s/@WHAT@/$WHAT/g" -e "s|@HINT@|$HINT|g" "$STAGE/DEBIAN/postinst" "$STAGE/DEBIAN/prerm" "$STAGE/DEBIAN/postrm"
chmod 755 "$STAGE/DEBIAN/postinst" "$STAGE/DEBIAN/prerm" "$STAGE/DEBIAN/postrm"

build_deb "$STAGE" "$PACKAGE"
OUT=dist/${PACKAGE}_${VERSION}_${ARCH}.deb
echo "package: Depends: $DEPENDS, passwd"

# Every dependency must resolve in Debian 12 for that architecture (an empty armel system through
# build-pi.sh's private apt configuration; this machine's apt for amd64).
apt_opts=()
if [[ $ARCH == armel ]]; then
  apt_opts=(-o APT::Architecture=armel -o APT::Architectures::=armel -o Dir::State="$CACHE/apt/state"
    -o Dir::State::status="$CACHE/apt/state/status" -o Dir::Cache="$CACHE/apt/cache" -o Debug::NoLocking=1)
fi
if plan=$(apt-get "${apt_opts[@]}" -o APT::Install-Recommends=0 -s install "./$OUT" "./$COMMON_OUT" 2>&1) &&
    grep -q "^Inst $PACKAGE " <<< "$plan"; then
  echo "package: installable on Debian 12 $ARCH ($(grep -c '^Inst ' <<< "$plan") packages with its dependencies)"
else
  echo "package: $OUT does not resolve on Debian 12 $ARCH:"; echo "$plan" | tail -5; exit 1
fi
