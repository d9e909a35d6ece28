#!/usr/bin/env bash
# CI: the round trip through the capture extra (lexicon import-pose on videos signtrans
# renders), in a venv of its own beside the main environment, so that the main one keeps
# testing the message a user without the extra gets. MediaPipe 0.10.14 is the last release
# with the Holistic models in its wheel (docs/pose-import.md); its wheels are for Python
# 3.9-3.12 and coexist with numpy 2. Its jax/jaxlib requirement (350 MB) is for
# mediapipe's model maker, which the tracker never imports, so the runtime dependencies
# are installed by name instead.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-python3}
if ! "$PY" -c 'import sys; sys.exit(not ((3, 9) <= sys.version_info[:2] <= (3, 12)))'; then
    echo "ci-capture: skipped, mediapipe 0.10.14 has no wheel for $("$PY" -V)"
    exit 0
fi
venv=${CAPTURE_VENV:-build/capture-venv}
if [ ! -x "$venv/bin/python" ]; then
    "$PY" -m venv --system-site-packages "$venv"
fi
"$venv/bin/python" -m pip install -q --no-deps 'mediapipe==0.10.14'
"$venv/bin/python" -m pip install -q absl-py attrs flatbuffers 'protobuf>=4.25.3,<5' \
    opencv-contrib-python matplotlib
"$venv/bin/python" -m pytest -q -p no:cacheprovider -m 'slow or not slow' \
    tests/test_import_pose.py -k round_trip
