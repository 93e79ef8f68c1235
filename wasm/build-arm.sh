#!/usr/bin/env bash
# Cortex-M4F check of the SPIDAR-H core with Debian's gcc-arm-none-eabi: every core source
# compiles freestanding with -Werror, no object needs a symbol the core does not define
# itself, and a -nostdlib link (no libc, libm or libgcc) succeeds. Prints the footprint.
#   wasm/build-arm.sh
set -euo pipefail
export LC_ALL=C
here=$(cd "$(dirname "$0")" && pwd)
cc=${ARM_CC:-arm-none-eabi-gcc}
command -v "$cc" >/dev/null || { echo "build-arm.sh: $cc not found (apt install gcc-arm-none-eabi)" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Hard-float FPv4-SP: the core is single precision only (-Wdouble-promotion), so every
# float operation, sqrt included, is an FPU instruction. -fno-tree-loop-distribute-patterns
# keeps GCC from turning freestanding.c's loops back into memcpy/memset calls.
cflags=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2 -std=c11
        -ffreestanding -nostdlib -fno-math-errno -fno-builtin -fno-tree-loop-distribute-patterns
        -ffunction-sections -fdata-sections
        -Wall -Wextra -Wshadow -Wdouble-promotion -Wstrict-prototypes -Werror)
objs=()
for src in "$here"/spidar/*.c "$here"/test/arm_link_check.c; do
  [[ $(basename "$src") == wasm_exports.c ]] && continue # the WebAssembly binding only
  obj="$tmp/$(basename "${src%.c}").o"
  "$cc" "${cflags[@]}" -I"$here/spidar" -c "$src" -o "$obj"
  objs+=("$obj")
done

# Every undefined symbol of every object must be defined by another object of the core.
arm-none-eabi-nm -u "${objs[@]}" | awk 'NF == 2 {print $2}' | sort -u >"$tmp/undefined"
arm-none-eabi-nm --defined-only "${objs[@]}" | awk 'NF == 3 {print $3}' | sort -u >"$tmp/defined"
missing=$(comm -23 "$tmp/undefined" "$tmp/defined")
if [[ -n $missing ]]; then
  echo "build-arm.sh: the core needs symbols it does not define:" >&2
  echo "$missing" >&2
  exit 1
fi

"$cc" "${cflags[@]}" -nostartfiles -Wl,--entry=spidar_link_entry -Wl,--gc-sections \
  -o "$tmp/spidar_link_check.elf" "${objs[@]}"
echo "build-arm.sh: ${#objs[@]} objects compiled for Cortex-M4F; -nostdlib link resolved; footprint:"
arm-none-eabi-size "$tmp/spidar_link_check.elf"
