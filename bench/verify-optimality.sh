#!/usr/bin/env bash
# Our claims checked by another solver: each problem file is solved by the CLI; where it says
# `optimal` its answer's first levels, and where it says `infeasible` the rows alone, are checked
# by bench/verify-optimality.py (CBC, Debian's coinor-cbc). One line per file, then the counts.
# Exit 1 when any claim has a counterexample (a better point, or any point of an infeasible
# claim, that CBC found and the script checked) or the check failed. With --all, answers not claimed optimal are checked too (a counterexample there is no false claim,
# only a better point the solver missed, and does not fail the run).
# Usage: bench/verify-optimality.sh [--cli PATH] [--levels K] [--seconds S] [--time-limit T] [--all] FILE...
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=build/app/iastudio-cli
levels=3
seconds=60
limit=10
all=0
files=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cli) cli=$2; shift 2 ;;
    --levels) levels=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --time-limit) limit=$2; shift 2 ;;
    --all) all=1; shift ;;
    *) files+=("$1"); shift ;;
  esac
done
command -v cbc > /dev/null || { echo "needs CBC: apt-get install coinor-cbc" >&2; exit 3; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
proved=0 counter=0 undecided=0 skipped=0 missed=0
for f in "${files[@]}"; do
  name=$(basename "$f")
  answer="$work/answer.json"
  # Its exit status says infeasible or no point as well: the JSON's status is what counts.
  "$cli" solve-problem "$f" --json --time-limit "$limit" > "$answer" 2> /dev/null
  if ! status=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['status'])" \
    "$answer" 2> /dev/null); then
    echo "$name: the CLI printed no answer"; counter=$((counter + 1)); continue
  fi
  if [[ "$status" != optimal && "$status" != infeasible &&
    ( $all -eq 0 || "$status" != feasible-not-proved-optimal ) ]]; then
    echo "$name: $status, not checked"; skipped=$((skipped + 1)); continue
  fi
  started=$(date +%s.%N)
  out=$(python3 "$here/verify-optimality.py" "$f" "$answer" --levels "$levels" --seconds "$seconds")
  rc=$?
  took=$(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  echo "$name ($status): $(echo "$out" | tr '\n' ';' | sed 's/;$//') ($took s)"
  case $rc in
    0) proved=$((proved + 1)) ;;
    3) undecided=$((undecided + 1)) ;;
    1) if [[ "$status" != feasible-not-proved-optimal ]]; then counter=$((counter + 1))
       else missed=$((missed + 1)); fi ;;
    *) echo "$name: the check itself failed ($rc)"; counter=$((counter + 1)) ;;
  esac
done
echo "files ${#files[@]}: every checked level proved $proved, a level undecided $undecided," \
  "a claimed optimum beaten or a failure $counter, an unproved answer beaten $missed, not" \
  "checked $skipped"
[[ $counter -eq 0 ]]
