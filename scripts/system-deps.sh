#!/usr/bin/env bash
# System packages signtrans and its tests need on a Debian/Ubuntu machine: Mesa's EGL and
# llvmpipe for headless OpenGL (present on most images), and ffmpeg, whose ffprobe and ffmpeg
# commands are the independent decoders of the output tests, and the Cal3D library itself
# (libcal3d12-dev + g++), the reference that a slow test checks the avatar against. Installs
# only what is missing.
set -euo pipefail
need=()
command -v ffprobe >/dev/null 2>&1 || need+=(ffmpeg)
ls /usr/lib/*/libEGL_mesa.so.0 >/dev/null 2>&1 || need+=(libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1)
[ -e /usr/include/cal3d/cal3d.h ] || need+=(libcal3d12-dev)
command -v g++ >/dev/null 2>&1 || need+=(g++)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" = 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
