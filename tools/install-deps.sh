#!/bin/sh
# Installs the Debian packages the build needs when they are missing.
# As root it runs apt-get; as a plain user it prints the line to run.
# `install-deps.sh clang`: clang (with libFuzzer and the sanitizers'
# runtimes), for make fuzz.
# Slurm and munge run the one-node cluster of tests/scripts/slurm.sh.
if [ "$1" != clang ] && [ "$(id -u)" = 0 ] && ! { command -v sbatch >/dev/null 2>&1 &&
   [ -x /usr/sbin/slurmd ] && [ -x /usr/sbin/munged ]; }; then
    echo "installing slurm-wlm munge"
    DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null ||
        echo "warning: apt-get install slurm-wlm munge failed: tests/scripts/slurm.sh will skip" >&2
fi
if [ "$1" = clang ]; then
    command -v clang >/dev/null 2>&1 && exit 0
    PKGS=clang
    if [ "$(id -u)" = 0 ]; then
        echo "installing $PKGS"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq && apt-get install -y -qq $PKGS >/dev/null || {
            echo "error: apt-get install failed" >&2; exit 1; }
        exit 0
    fi
    echo "error: make fuzz needs clang; run:" >&2
    echo "  sudo apt-get install -y $PKGS" >&2
    exit 1
fi
PKGS="libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev libosd-dev libpng-dev libtiff-dev zlib1g-dev pkg-config g++ libxml2-utils libmicrohttpd-dev chromium"
if pkg-config --exists OpenEXR OpenImageIO zlib libpng libtiff-4 2>/dev/null && command -v g++ >/dev/null 2>&1 &&
   command -v xmllint >/dev/null 2>&1 && command -v idiff >/dev/null 2>&1 &&
   [ -f /usr/include/microhttpd.h ] && command -v chromium >/dev/null 2>&1 &&
   [ -f /usr/include/opensubdiv/far/patchTable.h ]; then
    exit 0
fi
if [ "$(id -u)" = 0 ]; then
    echo "installing build dependencies: $PKGS"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y -qq $PKGS >/dev/null || {
        echo "error: apt-get install failed" >&2; exit 1; }
else
    echo "error: missing build dependencies; run:" >&2
    echo "  sudo apt-get install -y $PKGS" >&2
    exit 1
fi
