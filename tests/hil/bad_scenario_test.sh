#!/usr/bin/env bash
# A bad scenario gives exactly one line on stderr, `haptos-simboard: FILE:LINE:COL: KEY: reason`,
# exit status 2, and creates no output directory (issue 4: "a bad scenario writes nothing").
# usage: bad_scenario_test.sh SIMBOARD SCENARIO EXPECTED_STDERR_REGEX
set -u
simboard="$1"; scenario="$2"; expected="$3"
out="$(mktemp -d)/out"
stderr_file="$(mktemp)"
"$simboard" "$scenario" --out "$out" --quiet 2>"$stderr_file" >/dev/null
rc=$?
lines=$(wc -l <"$stderr_file")
msg="$(cat "$stderr_file")"
rm -f "$stderr_file"
fail() { echo "FAIL: $*"; echo "stderr: $msg"; exit 1; }
[[ $rc -eq 2 ]] || fail "exit status $rc, expected 2"
[[ $lines -eq 1 ]] || fail "$lines lines on stderr, expected 1"
[[ "$msg" =~ $expected ]] || fail "message does not match /$expected/"
[[ ! -e "$out" ]] || fail "output directory $out was created"
ls "$(dirname "$out")" | grep -q . && fail "something was written next to $out"
echo "PASS: $msg"
