#!/usr/bin/env bash
# Idempotent set-up behind the README's commands: npm packages from the lockfile; with --browser Debian's
# Chromium for the e2e tests (unless RVH_CHROMIUM names another; never a downloaded browser) and the CJK fonts
# its Japanese screens need; with --c the
# C toolchains of the SPIDAR-H core (CMake, Debian's emscripten, gcc-arm-none-eabi).
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  echo "setup: installing npm packages (npm ci)"
  npm ci --no-audit --no-fund
fi

apt_install() {
  local sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$@"
}

if [[ " $* " == *" --browser "* ]]; then
  if [[ -z "${RVH_CHROMIUM:-}" && ! -x /usr/bin/chromium ]]; then
    echo "setup: installing Debian's chromium for the browser tests"
    apt_install chromium
  fi
  # Japanese in screenshots and pixel tests as glyphs, not boxes.
  if [[ ! -d /usr/share/fonts/opentype/noto ]] || ! ls /usr/share/fonts/opentype/noto/NotoSansCJK* >/dev/null 2>&1; then
    echo "setup: installing fonts-noto-cjk for the browser tests' Japanese"
    apt_install fonts-noto-cjk
  fi
fi

if [[ " $* " == *" --c "* ]]; then
  missing=()
  command -v cmake >/dev/null || missing+=(cmake)
  command -v emcc >/dev/null || missing+=(emscripten)
  [[ -d /usr/share/nodejs/acorn ]] || missing+=(node-acorn)
  command -v arm-none-eabi-gcc >/dev/null || missing+=(gcc-arm-none-eabi)
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]} for the C device core"
    apt_install "${missing[@]}"
  fi
fi
