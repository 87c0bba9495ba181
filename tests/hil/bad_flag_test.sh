#!/usr/bin/env bash
# Bad command lines: one line on stderr and exit status 2, nothing run.
# usage: bad_flag_test.sh SIMBOARD SCENARIO
set -u
simboard="$1"; scenario="$2"
check() {
  local want_rc="$1"; shift
  local err; err="$("$simboard" "$@" 2>&1 >/dev/null)"; local rc=$?
  [[ $rc -eq $want_rc ]] || { echo "FAIL: '$*' exited $rc, expected $want_rc: $err"; exit 1; }
  [[ $(printf '%s\n' "$err" | wc -l) -eq 1 ]] || { echo "FAIL: '$*' printed: $err"; exit 1; }
  echo "ok: $* -> $err"
}
check 2 "$scenario" --no-such-flag
check 2
check 2 /nonexistent/scenario.toml
echo PASS
