#!/usr/bin/env bash
# Regenerate signtrans/player/vendor/three.bundle.min.js from the npm package `three`, so that
# `signtrans player` works offline and without npm (the bundle ships inside the Python
# package). Run it only to upgrade three.js; it needs npm and the registry.
#
# Why a bundle and not three.module.min.js: the player must work when opened from file://, and
# browsers refuse ES module scripts (and fetch) from file:// pages (Chromium: "origin 'null'
# has been blocked by CORS policy"). So esbuild bundles three.js with the two add-ons the
# player uses (GLTFLoader, OrbitControls) into one minified classic script that defines the
# global `THREE`. three.js is MIT licensed: its licence is copied beside the bundle and kept
# in the bundle's banner.
set -euo pipefail
THREE_VERSION="${THREE_VERSION:-0.187.0}"
ESBUILD_VERSION="${ESBUILD_VERSION:-0.25.12}"
here="$(cd "$(dirname "$0")/.." && pwd)"
out="$here/signtrans/player/vendor"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
npm init -y >/dev/null
npm install --silent --no-audit --no-fund "three@$THREE_VERSION" "esbuild@$ESBUILD_VERSION"
cat > entry.js <<'JS'
export * from 'three';
export { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
export { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
JS
banner="/*! three.js r$(echo "$THREE_VERSION" | cut -d. -f2) (npm three@$THREE_VERSION) with GLTFLoader and OrbitControls, bundled by scripts/vendor-three.sh. Copyright 2010-2026 three.js authors. MIT licence: three.LICENSE.txt */"
npx esbuild entry.js --bundle --minify --format=iife --global-name=THREE \
  --target=es2020 --legal-comments=none "--banner:js=$banner" --outfile="$out/three.bundle.min.js"
cp node_modules/three/LICENSE "$out/three.LICENSE.txt"
echo "three@$THREE_VERSION" > "$out/three.VERSION"
ls -l "$out"
