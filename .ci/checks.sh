#!/usr/bin/env bash
# The static checks and the C core's tests of `npm test`, run side by side (each is one process; alone they leave a
# core idle): type check, layer check, formatting, lint, CTest. Each one's output is printed whole, in this order;
# any failure fails the run.
set -uo pipefail
cd "$(dirname "$0")/.."
names=(typecheck check:layers format:check lint test:c)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pids=()
for i in "${!names[@]}"; do
  npm run --silent "${names[$i]}" >"$dir/$i.log" 2>&1 &
  pids+=($!)
done
failed=()
for i in "${!names[@]}"; do
  wait "${pids[$i]}" || failed+=("${names[$i]}")
  echo "== ${names[$i]}"
  cat "$dir/$i.log"
done
if ((${#failed[@]})); then
  echo "checks failed: ${failed[*]}" >&2
  exit 1
fi
