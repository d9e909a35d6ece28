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

# glTF export and the web player (issue 17): Node.js + npm run the Khronos glTF-Validator
# (tests/js/, pinned by its package-lock.json), chromium + chromium-driver run the player's
# browser tests (driven by Selenium), and Blender 3.4 (Debian bookworm, with python3-numpy)
# checks the import.
# Each is installed only when missing; a machine where apt cannot install them skips those
# tests with a reason.
web=()
command -v node >/dev/null 2>&1 || web+=(nodejs)
command -v npm >/dev/null 2>&1 || web+=(npm)
command -v chromium >/dev/null 2>&1 || web+=(chromium)
command -v chromedriver >/dev/null 2>&1 || web+=(chromium-driver)
command -v blender >/dev/null 2>&1 || web+=(blender)
# Blender's glTF importer needs numpy in the system Python that Debian's Blender embeds
[ -d /usr/lib/python3/dist-packages/numpy ] || web+=(python3-numpy)
if [ ${#web[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" = 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq || true
  $sudo apt-get install -y -qq --no-install-recommends "${web[@]}" >/dev/null \
    || echo "system-deps: could not install ${web[*]}; the tests that need them will skip" >&2
fi
if command -v npm >/dev/null 2>&1 && [ ! -d "$(dirname "$0")/../tests/js/node_modules/gltf-validator" ]; then
  npm ci --silent --no-audit --no-fund --prefix "$(dirname "$0")/../tests/js" \
    || echo "system-deps: npm ci in tests/js failed; the glTF validator test will skip" >&2
fi
