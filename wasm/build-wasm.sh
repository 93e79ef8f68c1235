#!/usr/bin/env bash
# Builds the SPIDAR-H core as a standalone WebAssembly module with no imports:
# public/wasm/spidar_core.wasm (committed). Uses Debian's emscripten 3.1.6 (clang 14) to
# compile and its wasm-ld to link; emcc's own link step insists on a runtime (an entry
# point, stackAlloc, errno) that a -nostdlib module does not have.
#   wasm/build-wasm.sh          rebuild the committed module
#   wasm/build-wasm.sh --check  rebuild into a temp dir and fail if it differs
# The build is reproducible: the same toolchain gives the same bytes.
set -euo pipefail
export LC_ALL=C
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs} # emcc 3.1.6 needs node-acorn from here

here=$(cd "$(dirname "$0")" && pwd)
out="$here/../public/wasm/spidar_core.wasm"
check=0
[[ ${1:-} == --check ]] && check=1

emcc=${EMCC:-emcc}
wasm_ld=${WASM_LD:-$(command -v wasm-ld || command -v wasm-ld-14 || true)}
[[ -n $wasm_ld ]] || { echo "build-wasm.sh: wasm-ld not found (apt install lld)" >&2; exit 1; }
command -v "$emcc" >/dev/null || { echo "build-wasm.sh: emcc not found (apt install emscripten)" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Same warnings as the native build; -fno-builtin keeps freestanding.c's loops from being
# turned into calls to the functions they implement.
cflags=(-O3 -std=c11 -ffreestanding -fno-builtin -fno-math-errno
        -Wall -Wextra -Wshadow -Wdouble-promotion -Wstrict-prototypes -Werror)
objs=()
for src in "$here"/spidar/*.c; do
  obj="$tmp/$(basename "${src%.c}").o"
  "$emcc" "${cflags[@]}" -c "$src" -o "$obj"
  objs+=("$obj")
done

# 2 pages (128 KiB) of fixed memory, stack first so an overflow traps instead of
# overwriting data; no growth, so JavaScript views on the memory never go stale.
"$wasm_ld" --no-entry --strip-all --gc-sections --stack-first -z stack-size=16384 \
  --initial-memory=131072 --max-memory=131072 -o "$tmp/spidar_core.wasm" "${objs[@]}"

# The module must load with an empty import object and speak ABI version 1.
node --input-type=module - "$tmp/spidar_core.wasm" <<'JS'
import { readFileSync } from 'node:fs';
const bytes = readFileSync(process.argv[2]);
const { module, instance } = await WebAssembly.instantiate(bytes, {});
const imports = WebAssembly.Module.imports(module);
if (imports.length) throw new Error(`unexpected imports: ${JSON.stringify(imports)}`);
if (instance.exports.spidar_abi_version() !== 1) throw new Error('ABI version is not 1');
console.log(`spidar_core.wasm: ${bytes.length} bytes, ${WebAssembly.Module.exports(module).length} exports, no imports`);
JS

if ((check)); then
  if ! cmp -s "$tmp/spidar_core.wasm" "$out"; then
    echo "build-wasm.sh --check: $out differs from a fresh build; run wasm/build-wasm.sh and commit it" >&2
    exit 1
  fi
  echo "build-wasm.sh --check: committed module is up to date"
else
  mkdir -p "$(dirname "$out")"
  cp "$tmp/spidar_core.wasm" "$out"
  echo "wrote $out"
fi
