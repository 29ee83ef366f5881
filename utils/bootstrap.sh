#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Sets up the managed ns-3.37 tree that the root `./ns3` and `./test.py` forward to:
# Debian packages (the build's, numpy, scipy and matplotlib for scenarios/report.py, optuna for
# scenarios/calibrate.py), the ns-3.37 source (checked by SHA-256 and cached outside the clone),
# the module linked in as contrib/intent-sharing, configure and build with every core and ccache.
#
# Usage: utils/bootstrap.sh [default|optimized]     (profile; default: "default")
#        utils/bootstrap.sh patch-stubs NS3_TREE    (only the stub-header change, see below)
#
# Environment:
#   INTENT_SHARING_NS3_SOURCE  an ns-3.37 tarball (ns-allinone-3.37.tar.bz2 or Debian's
#                              ns3_3.37.orig.tar.bz2) or an unpacked ns-3.37 / ns-allinone-3.37
#                              tree to use instead of Debian's source package (offline, clusters)
#   INTENT_SHARING_CACHE       download cache (default: ${XDG_CACHE_HOME:-~/.cache}/intent-sharing)
#   INTENT_SHARING_JOBS        build jobs (default: number of cores)
#   INTENT_SHARING_NO_APT=1    never call apt-get (the packages must already be there)
#   INTENT_SHARING_WERROR=1    compiler warnings in the module's own files fail the build
#                              (ns-3's --enable-werror flags, for this module only; the CI sets it)
set -euo pipefail

NS3_VERSION=3.37
NS3_DEB_VERSION=3.37-2
NS3_TARBALL=ns3_${NS3_VERSION}.orig.tar.bz2
NS3_SHA256=dfa5ca1994ff3dbe1d4b23cef54e05e6079f5707a2ed6055f717bdd5b458c38d
MODULES="wave;stats;intent-sharing"
# The build's, then scenarios/report.py's statistics and plots and scenarios/calibrate.py's
# optimiser (for /usr/bin/python3).
PACKAGES="g++ cmake ninja-build ccache libeigen3-dev libsqlite3-dev pkg-config python3 bzip2
python3-numpy python3-scipy python3-matplotlib python3-optuna"
# What the module links into ns-3's contrib/ (everything the module's CMake needs).
MODULE_ENTRIES="CMakeLists.txt model helper examples test doc"

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PROFILE=${1:-default}
[ "$PROFILE" = patch-stubs ] && PROFILE=default # utils/bootstrap.sh patch-stubs TREE (below)
case "$PROFILE" in
default | optimized) ;;
*)
    echo "bootstrap: unknown build profile '$PROFILE' (use default or optimized)" >&2
    exit 2
    ;;
esac
TREE="$ROOT/build/ns-$NS3_VERSION-$PROFILE"
CACHE=${INTENT_SHARING_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/intent-sharing}
JOBS=${INTENT_SHARING_JOBS:-$(nproc)}
WERROR=${INTENT_SHARING_WERROR:-0}
case "$WERROR" in
0) WERROR=OFF ;;
1) WERROR=ON ;;
*) echo "bootstrap: INTENT_SHARING_WERROR=$WERROR (use 0 or 1)" >&2; exit 2 ;;
esac

log() { echo "[intent-sharing] $*" >&2; }
die() {
    echo "[intent-sharing] error: $*" >&2
    exit 1
}

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
        die "need root to run: $*"
    fi
}

apt_updated=0
apt_update() {
    [ $apt_updated = 1 ] && return 0
    log "apt-get update"
    as_root apt-get update -qq
    apt_updated=1
}

install_packages() {
    local missing="" p
    for p in $PACKAGES; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
    done
    [ -z "$missing" ] && return 0
    [ "${INTENT_SHARING_NO_APT:-0}" = 1 ] && die "missing packages:$missing (INTENT_SHARING_NO_APT=1)"
    apt_update
    log "installing:$missing"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        $missing >/dev/null
}

sha_ok() { [ "$(sha256sum "$1" | cut -d' ' -f1)" = "$NS3_SHA256" ]; }

# Adds deb-src entries mirroring the machine's own deb entries (no host name of ours).
ensure_deb_src() {
    if grep -rqsE '^(deb-src|Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/; then
        return 0
    fi
    log "no deb-src entry: deriving one from the existing apt sources"
    local f out=/etc/apt/sources.list.d/intent-sharing-deb-src
    for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] || continue
        grep -q '^URIs:.*debian' "$f" || continue
        sed -e 's/^Types:.*/Types: deb-src/' "$f" | as_root tee -a "$out.sources" >/dev/null
        echo | as_root tee -a "$out.sources" >/dev/null
    done
    if [ -f /etc/apt/sources.list ]; then
        sed -n -e 's/^deb \(.*\)/deb-src \1/p' /etc/apt/sources.list | as_root tee "$out.list" >/dev/null
    fi
    apt_updated=0
}

# Puts a verified ns-3.37 tarball into the cache, or prints the path of an unpacked tree.
fetch_source() {
    local src=${INTENT_SHARING_NS3_SOURCE:-}
    if [ -n "$src" ]; then
        [ -e "$src" ] || die "INTENT_SHARING_NS3_SOURCE=$src does not exist"
        if [ -d "$src" ]; then
            echo "$src"
            return 0
        fi
        sha_ok "$src" || die "$src: SHA-256 differs from the ns-3.37 release ($NS3_SHA256)"
        echo "$src"
        return 0
    fi
    mkdir -p "$CACHE"
    if [ -f "$CACHE/$NS3_TARBALL" ] && sha_ok "$CACHE/$NS3_TARBALL"; then
        echo "$CACHE/$NS3_TARBALL"
        return 0
    fi
    [ "${INTENT_SHARING_NO_APT:-0}" = 1 ] && die "no ns-3.37 source: set INTENT_SHARING_NS3_SOURCE"
    ensure_deb_src
    apt_update
    log "downloading Debian's source package ns3 $NS3_DEB_VERSION into $CACHE"
    local tmp
    tmp=$(mktemp -d "$CACHE/download.XXXXXX")
    (cd "$tmp" && apt-get source --download-only -qq "ns3=$NS3_DEB_VERSION" >/dev/null) ||
        die "apt-get source ns3=$NS3_DEB_VERSION failed"
    [ -f "$tmp/$NS3_TARBALL" ] || die "the source package has no $NS3_TARBALL"
    sha_ok "$tmp/$NS3_TARBALL" || die "$NS3_TARBALL: SHA-256 differs from the ns-3.37 release"
    mv "$tmp/$NS3_TARBALL" "$CACHE/$NS3_TARBALL"
    rm -rf "$tmp"
    echo "$CACHE/$NS3_TARBALL"
}

# ns-3 puts stub headers into build/include/ns3 that #include the real header by its absolute
# path. Those paths end up in every preprocessed file, so ccache could not serve a second clone
# (another path) from the first one's cache. One line of ns-3's CMake is changed to write the
# include relative to the stub instead; the build is otherwise ns-3's own.
patch_stub_headers() {
    local f="$1/build-support/macros-and-definitions.cmake"
    grep -q 'RELATIVE_HEADER_PATH' "$f" && return 0
    grep -q '"#include \\"${ABSOLUTE_HEADER_PATH}\\"\\n"' "$f" ||
        die "unexpected ns-3 build-support (stub headers): $f"
    sed -i -e 's|^\( *\)file(WRITE ${outputdir}/${header_name}$|\1file(RELATIVE_PATH RELATIVE_HEADER_PATH ${outputdir} ${ABSOLUTE_HEADER_PATH})\n\1file(WRITE ${outputdir}/${header_name}|' \
        -e 's|"#include \\"${ABSOLUTE_HEADER_PATH}\\"\\n"|"#include \\"${RELATIVE_HEADER_PATH}\\"\\n"|' "$f"
    grep -q '"#include \\"${RELATIVE_HEADER_PATH}\\"\\n"' "$f" || die "could not patch $f"
}

unpack_tree() {
    [ -f "$TREE/.intent-sharing-unpacked" ] && return 0
    local src
    src=$(fetch_source)
    log "unpacking ns-$NS3_VERSION into $TREE"
    rm -rf "$TREE" "$TREE.tmp"
    mkdir -p "$TREE.tmp"
    if [ -d "$src" ]; then
        [ -d "$src/ns-$NS3_VERSION" ] && src="$src/ns-$NS3_VERSION"
        [ -f "$src/ns3" ] && [ -d "$src/src/wave" ] || die "$src is not an ns-3.37 tree"
        cp -a "$src/." "$TREE.tmp/"
        rm -rf "$TREE.tmp/cmake-cache" "$TREE.tmp/build" "$TREE.tmp/.lock-ns3"*
    else
        tar -xjf "$src" -C "$TREE.tmp" --strip-components=2 "ns-allinone-$NS3_VERSION/ns-$NS3_VERSION"
    fi
    [ -d "$TREE.tmp/src/wave" ] || die "the unpacked source has no src/wave"
    patch_stub_headers "$TREE.tmp"
    mv "$TREE.tmp" "$TREE"
    touch "$TREE/.intent-sharing-unpacked"
}

# contrib/intent-sharing is a real folder whose entries link back to the clone: linking the
# clone itself would put the tree inside its own contrib (an endless path for ns-3's scripts).
link_module() {
    local dir="$TREE/contrib/intent-sharing" e
    mkdir -p "$dir"
    for e in $MODULE_ENTRIES; do
        if [ ! -L "$dir/$e" ]; then
            rm -rf "${dir:?}/$e"
            ln -s "../../../../$e" "$dir/$e"
        fi
    done
}

ccache_env() {
    # Paths differ between clones: ccache hashes them relative to the tree, ignores the
    # compile directory and ns-3's PROJECT_SOURCE_PATH define (set on every file, used by
    # none), so that a second clone on the same machine hits the cache for all of ns-3.
    export CCACHE_BASEDIR="$TREE"
    export CCACHE_NOHASHDIR=1
    export CCACHE_IGNOREOPTIONS='-DPROJECT_SOURCE_PATH=*'
    export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}
    export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-8G}
}

# ns-3 writes a header's stub in build/include/ns3 once and never rewrites it: a header of the
# module that moved (model/ into its folders) would keep a stub pointing at the old place. Stubs
# of this module whose target no longer exists are removed before configuring (ns-3 writes them
# anew).
remove_stale_stubs() {
    local dir="$TREE/build/include/ns3" f target
    [ -d "$dir" ] || return 0
    for f in "$dir"/*.h; do
        target=$(sed -n 's|^#include "\(.*contrib/intent-sharing/.*\)"$|\1|p' "$f")
        [ -n "$target" ] && [ ! -e "$dir/$target" ] && rm -f "$f"
    done
    return 0
}

configure_tree() {
    local stamp="$TREE/.intent-sharing-configured"
    # Reconfigure when the module's CMake files change (new sources, examples, tests).
    local want
    want=$( (cat "$ROOT/CMakeLists.txt" "$ROOT/examples/CMakeLists.txt" "$0"; echo "werror=$WERROR") |
        sha256sum | cut -d' ' -f1)
    if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && [ -f "$TREE/cmake-cache/build.ninja" ]; then
        return 0
    fi
    remove_stale_stubs
    local profile_flags
    if [ "$PROFILE" = optimized ]; then
        profile_flags="--build-profile=optimized"
    else
        profile_flags="--build-profile=default"
    fi
    log "configuring ns-$NS3_VERSION ($PROFILE): modules $MODULES, module warnings as errors $WERROR"
    # Precompiled headers are off: a header precompiled in one clone differs from another
    # clone's, which would defeat ccache across clones.
    (cd "$TREE" && ./ns3 configure -G Ninja $profile_flags --enable-examples --enable-tests \
        --disable-python-bindings --disable-gtk --disable-werror --disable-precompiled-headers \
        --enable-modules="$MODULES" --filter-module-examples-and-tests=intent-sharing \
        -- -DINTENT_SHARING_WERROR="$WERROR" >"$TREE/configure.log" 2>&1) ||
        {
            tail -30 "$TREE/configure.log" >&2
            die "configure failed (full log: $TREE/configure.log)"
        }
    echo "$want" >"$stamp"
}

build_tree() {
    log "building ns-$NS3_VERSION ($PROFILE) with $JOBS jobs"
    cmake --build "$TREE/cmake-cache" -j "$JOBS" || die "build failed"
}

if [ "${1:-}" = patch-stubs ]; then
    patch_stub_headers "${2:?usage: utils/bootstrap.sh patch-stubs NS3_TREE}"
    exit 0
fi
install_packages
unpack_tree
link_module
ccache_env
configure_tree
build_tree
