#!/usr/bin/env bash
# haptos-viz on recordings, as a user runs it (host/viz/README.md "Telemetry"): a snapshot, a short
# video, a PNG sequence and the plots succeed and leave valid files of the stated size; bad flags
# exit 2, bad files and a missing ffmpeg or gnuplot (simulated with an empty PATH) exit 1; every
# failure is one line on stderr and leaves no output behind.
# Usage: viz_cli_test.sh HAPTOS_VIZ MAKE_RECORDING SCRATCH_DIR
set -u
VIZ="$1"; MAKE="$2"; DIR="$3/viz-cli-$$"
rm -rf "$DIR"; mkdir -p "$DIR"
trap 'rm -rf "$DIR"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# png_size FILE → "WxH" when FILE starts with the PNG signature and an IHDR chunk, else "".
png_size() {
  [[ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" == "89504e470d0a1a0a" ]] || return 0
  [[ "$(od -An -c -j12 -N4 "$1" | tr -d ' \n')" == "IHDR" ]] || return 0
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  echo "${w}x${h}"
}

# expect_fail STATUS WORDS -- ARGS...: the exit status, and the error as the last stderr line
# "haptos-viz: ...WORDS..." (progress lines such as the recording's summary may come before it;
# a bad command line prints nothing else).
expect_fail() {
  local want="$1" words="$2"; shift 3
  local err rc=0 last
  err="$("$@" 2>&1 >/dev/null)" || rc=$?
  last="$(printf '%s\n' "$err" | tail -n 1)"
  [[ $rc -eq $want ]] || fail "exit $rc (want $want): $*"
  [[ $want -ne 2 || "$(printf '%s\n' "$err" | wc -l)" -eq 1 ]] || fail "not one line: $err"
  [[ "$last" == "haptos-viz: "*"$words"* ]] || fail "'$words' not in: $err"
}

REC="$DIR/wall.htrec"
"$MAKE" "$REC" || { echo "FAIL: cannot make the recording"; exit 1; }

# Success paths.
"$VIZ" --replay "$REC" --snapshot 1.2 --out "$DIR/snap.png" --size 320x240 2>/dev/null \
  || fail "snapshot"
[[ "$(png_size "$DIR/snap.png")" == "320x240" ]] || fail "snapshot is not a 320x240 PNG"
"$VIZ" --replay "$REC" --frames "$DIR/frames" --fps 10 --size 160x120 --supersample 1 2>/dev/null \
  || fail "frames"
n=$(ls "$DIR/frames" | wc -l)
[[ $n -eq 15 ]] || fail "frames: $n PNGs for 1.495 s at 10 fps (want 15)"
[[ "$(png_size "$DIR/frames/frame-00014.png")" == "160x120" ]] || fail "frame 14 is not 160x120"
if command -v ffmpeg >/dev/null; then
  "$VIZ" --replay "$REC" --video "$DIR/v.mp4" --fps 10 --size 160x120 --supersample 1 2>/dev/null \
    || fail "video"
  [[ -s "$DIR/v.mp4" && ! -e "$DIR/v.mp4.tmp" ]] || fail "video: no v.mp4 or a temp file left"
  [[ "$(head -c 8 "$DIR/v.mp4" | tail -c 4)" == "ftyp" ]] || fail "v.mp4 is not an MP4"
fi
if command -v gnuplot >/dev/null; then
  "$VIZ" --replay "$REC" --plot "$DIR/plots" 2>/dev/null || fail "plot"
  for p in joints torques force safety; do
    [[ "$(png_size "$DIR/plots/$p.png")" == "960x540" ]] || fail "plot $p.png is not a 960x540 PNG"
  done
  [[ "$(head -c 14 "$DIR/plots/telemetry.csv")" == "t_rx_ns,seq,t_" ]] || fail "telemetry.csv header"
  [[ $(wc -l < "$DIR/plots/telemetry.csv") -eq 301 ]] || fail "telemetry.csv: not 300 rows"
  ls "$DIR/plots" | grep -q tmp && fail "plot: temp files left"
fi

# Bad flags: exit 2, nothing written.
expect_fail 2 "--snapshot T" -- "$VIZ" --replay "$REC" --out "$DIR/x.png"
expect_fail 2 "one output" -- "$VIZ" --replay "$REC" --out "$DIR/x.png" --video "$DIR/x.mp4" --snapshot 0
expect_fail 2 "--replay: '$DIR/none.htrec' is not a file" -- "$VIZ" --replay "$DIR/none.htrec" --snapshot 0 --out "$DIR/x.png"
expect_fail 2 "--robot: 'kuka'" -- "$VIZ" --replay "$REC" --robot kuka --snapshot 0 --out "$DIR/x.png"
expect_fail 2 "--wall" -- "$VIZ" --replay "$REC" --wall plane:0,0,0,1 --snapshot 0 --out "$DIR/x.png"
expect_fail 2 "even width" -- "$VIZ" --replay "$REC" --video "$DIR/x.mp4" --size 321x240
expect_fail 2 "--video: '$DIR/x.avi' must name a .mp4" -- "$VIZ" --replay "$REC" --video "$DIR/x.avi"
expect_fail 2 "--fps" -- "$VIZ" --replay "$REC" --frames "$DIR/f2" --fps 0
expect_fail 2 "--plot needs --replay" -- "$VIZ" --live udp://127.0.0.1:0 --plot "$DIR/p2"
expect_fail 2 "frobnicate" -- "$VIZ" --replay "$REC" --frobnicate
# Bad files and missing programs: exit 1 (a missing program is found before any work: one line).
expect_fail 1 "ffmpeg is not on PATH" -- env PATH="$DIR/empty" "$VIZ" --replay "$REC" --video "$DIR/x.mp4"
[[ "$(env PATH="$DIR/empty" "$VIZ" --replay "$REC" --video "$DIR/x.mp4" 2>&1 | wc -l)" -eq 1 ]] \
  || fail "a missing ffmpeg is not reported in one line"
printf 'not a recording' > "$DIR/text.htrec"
expect_fail 1 "bad magic" -- "$VIZ" --replay "$DIR/text.htrec" --snapshot 0 --out "$DIR/x.png"
expect_fail 1 "has 6 joints" -- "$VIZ" --replay "$REC" --robot phantom10a --snapshot 0 --out "$DIR/x.png"
expect_fail 1 "gnuplot is not on PATH" -- env PATH="$DIR/empty" "$VIZ" --replay "$REC" --plot "$DIR/p3"
expect_fail 1 "no telemetry arrived" -- "$VIZ" --live udp://127.0.0.1:0 --duration 0.2 --out "$DIR/x.png"
for f in x.png x.mp4 x.mp4.tmp f2 p2 p3; do [[ -e "$DIR/$f" ]] && fail "$f was written"; done

# A sequence that fails mid-run (a frame no robot draws, at 0.7 s) exits 1 and leaves nothing:
# no DIR, no temporary sibling; an existing DIR keeps exactly what it had. A good run into an
# existing DIR adds its frames and leaves no temporary.
"$MAKE" "$DIR/bad.htrec" --bad-frame || { echo "FAIL: cannot make the bad recording"; exit 1; }
expect_fail 1 "has 5 joints" -- "$VIZ" --replay "$DIR/bad.htrec" --frames "$DIR/fbad" --fps 10 --size 160x120 --supersample 1
[[ -e "$DIR/fbad" ]] && fail "a failing --frames run left $DIR/fbad"
mkdir "$DIR/fkeep"; echo old > "$DIR/fkeep/keep.txt"
expect_fail 1 "has 5 joints" -- "$VIZ" --replay "$DIR/bad.htrec" --frames "$DIR/fkeep" --fps 10 --size 160x120 --supersample 1
[[ "$(ls "$DIR/fkeep")" == "keep.txt" ]] || fail "a failing --frames run changed an existing DIR: $(ls "$DIR/fkeep")"
"$VIZ" --replay "$REC" --frames "$DIR/fkeep" --fps 10 --size 160x120 --supersample 1 2>/dev/null \
  || fail "frames into an existing directory"
[[ $(ls "$DIR/fkeep" | wc -l) -eq 16 ]] || fail "frames into an existing DIR: $(ls "$DIR/fkeep" | wc -l) files (want 15 + keep.txt)"
ls -a "$DIR" | grep -q '\.tmp-' && fail "a temporary frames directory was left: $(ls -a "$DIR")"

# A damaged recording still draws, and says what it skipped.
cp "$REC" "$DIR/cut.htrec"; truncate -s -100 "$DIR/cut.htrec"
err="$("$VIZ" --replay "$DIR/cut.htrec" --snapshot 0.5 --out "$DIR/cut.png" --size 160x120 2>&1)" \
  || fail "damaged recording: exit $?"
[[ "$err" == *"1 damaged records skipped (first:"*"truncated"* ]] || fail "damage not reported: $err"

[[ $fails -eq 0 ]] && echo "viz_cli_test: all passed" || { echo "viz_cli_test: $fails failed"; exit 1; }
