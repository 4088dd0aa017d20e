#!/usr/bin/env bash
# One-time set-up on a fresh Debian machine that has only the Rust toolchain:
# GMP/MPFR (built from source by gmp-mpfr-sys, for inari and rug) need the system package m4.
set -euo pipefail
if ! command -v m4 >/dev/null 2>&1; then
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq m4
fi
