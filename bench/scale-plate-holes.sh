#!/usr/bin/env bash
# Engine and render scale on plate-holes-N, through the real CLI: for each N the median wall time
# and peak memory of `solve` (topology -> constraints -> intervals) and of `render` (the same plus
# display triangles, the VTK scene and one offscreen OSMesa frame). With --before CLI, the same
# runs of another build of the CLI beside ours, one after the other in this run.
# Usage: bench/scale-plate-holes.sh [--cli PATH] [--before PATH] [--runs R] [--no-render] N...
set -euo pipefail
cli=build/app/iastudio-cli
before=""
runs=3
render=1
sizes=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cli) cli=$2; shift 2 ;;
    --before) before=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --no-render) render=0; shift ;;
    *) sizes+=("$1"); shift ;;
  esac
done
[[ ${#sizes[@]} -gt 0 ]] || sizes=(1000 3333 10000)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# median of the numbers on stdin
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# measure BINARY COMMAND N: prints "seconds megabytes" (medians of the runs)
measure() {
  local binary=$1 command=$2 n=$3 times=() mems=()
  for ((r = 0; r < runs; ++r)); do
    local args=(solve "example:plate-holes-$n" --sweep-direction 0,0,-1)
    [[ $command == render ]] && args=(render "example:plate-holes-$n" --output "$out/p.png")
    /usr/bin/time -f "%e %M" -o "$out/t" "$binary" "${args[@]}" > /dev/null 2> "$out/err" ||
      { echo "failed: $binary ${args[*]}: $(tail -1 "$out/err")" >&2; echo "- -"; return; }
    read -r s kb < "$out/t"
    times+=("$s")
    mems+=("$((kb / 1024))")
  done
  echo "$(printf '%s\n' "${times[@]}" | median) $(printf '%s\n' "${mems[@]}" | median)"
}

echo "| N | curves | command | before s | before MB | s | MB |"
echo "| ---: | ---: | --- | ---: | ---: | ---: | ---: |"
for n in "${sizes[@]}"; do
  commands=(solve)
  [[ $render == 1 ]] && commands+=(render)
  for c in "${commands[@]}"; do
    b="- -"
    [[ -n $before ]] && b=$(measure "$before" "$c" "$n")
    a=$(measure "$cli" "$c" "$n")
    echo "| $n | $((3 * n + 12)) | $c | ${b% *} | ${b#* } | ${a% *} | ${a#* } |"
  done
done
