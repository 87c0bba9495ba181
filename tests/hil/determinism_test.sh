#!/usr/bin/env bash
# Lockstep is deterministic (DESIGN §5, issue 4): the same scenario run twice gives byte-identical
# ground truth (plant.csv: plant, card DACs and power, dead-man, injections — every step).
# usage: determinism_test.sh SIMBOARD SCENARIO WORKDIR
set -u
simboard="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
"$simboard" "$scenario" --quiet --out "$work/a" >/dev/null 2>&1
"$simboard" "$scenario" --quiet --out "$work/b" >/dev/null 2>&1
for f in a b; do
  [[ -f "$work/$f/plant.csv" ]] || { echo "FAIL: run $f left no plant.csv"; exit 1; }
done
if cmp -s "$work/a/plant.csv" "$work/b/plant.csv"; then
  echo "PASS: $(wc -l <"$work/a/plant.csv") rows identical"
else
  echo "FAIL: plant.csv differs between two lockstep runs:"; cmp "$work/a/plant.csv" "$work/b/plant.csv"
  exit 1
fi
