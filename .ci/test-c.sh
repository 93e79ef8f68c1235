#!/usr/bin/env bash
# The C device core's tests (CTest): native unit tests, the shared vectors, the committed WebAssembly
# module rebuilt from the sources byte for byte, and the freestanding Cortex-M build. The last two need
# Debian's emscripten and gcc-arm-none-eabi; missing toolchains fail here rather than skip in silence.
set -euo pipefail
cd "$(dirname "$0")/.."
for tool in cmake emcc arm-none-eabi-gcc; do
  command -v "$tool" >/dev/null || { echo "test-c: $tool is missing (bash .ci/setup.sh --c installs it)" >&2; exit 1; }
done
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}
cmake -S wasm -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native -j2 >/dev/null
ctest --test-dir build/native --output-on-failure
