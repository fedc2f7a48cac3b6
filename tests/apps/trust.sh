#!/usr/bin/env bash
# Untrusted inputs (docs/robustness.md, "Trust"): no input runs a command, no output replaces an
# input, a link or a device, and no control byte of an input reaches the terminal. Each CASE is
# one attack or one case of the output rule, run against the binary. /dev nodes: only
# /dev/null, /dev/stdout and /dev/full are written, and each must still be a character device
# (or, /dev/stdout, a link) afterwards; FIFOs are made in the scratch folder.
# The device case runs, where unshare -rm is allowed, under a private /dev (a tmpfs holding
# binds of the real /dev/null and /dev/full and the usual links): a binary that renamed over
# /dev/stdout (as 0.2.0 did, run as root) then damages only that copy, never the machine's.
# Usage: trust.sh CAC_BIN WORK_DIR CASE [TEST_DATA_DIR]   (the render cases need the data folder)
set -u
bin=$1; work=$2; case=$3; data=${4:-}
script=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")
expect=$(dirname "$script")/expect_exit.sh
if [ "$case" = csv_devices ] && [ -z "${CAC_TRUST_PRIVATE_DEV:-}" ] && unshare -rm true 2>/dev/null; then
  CAC_TRUST_PRIVATE_DEV=1 unshare -rm bash "$script" "$@"; rc=$?
  [ -c /dev/null ] && [ -c /dev/full ] && [ -L /dev/stdout ] || { echo "FAIL: /dev changed"; exit 1; }
  exit $rc
fi
if [ "${CAC_TRUST_PRIVATE_DEV:-}" = 1 ]; then
  dev=$(mktemp -d)
  mount -t tmpfs tmpfs "$dev" || exit 1
  for n in null full; do touch "$dev/$n"; mount --bind "/dev/$n" "$dev/$n" || exit 1; done
  for n in 0:stdin 1:stdout 2:stderr; do ln -s "/proc/self/fd/${n%%:*}" "$dev/${n#*:}"; done
  ln -s /proc/self/fd "$dev/fd"
  mount --rbind "$dev" /dev || exit 1  # with its binds of null and full
fi
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
devices_intact() {
  [ -c /dev/null ] && [ -c /dev/full ] || fail "/dev/null or /dev/full is no longer a device"
  [ -L /dev/stdout ] || [ -c /dev/stdout ] || fail "/dev/stdout was replaced"
}
# A one-cell sweep folder to compare and summarize (two trials, two epochs: instant).
small_sweep() { "$bin" sweep --algos cac --dts 0.02 --trials 2 --max-epochs 2 --threads 1 --quiet --out "$1" >/dev/null || fail "sweep"; }
# A preset file named as its "name" (the rule of presets/README.md), extending cac.
preset_file() {  # preset_file NAME SUMMARY -> writes "NAME.json"
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
name, summary = sys.argv[1], sys.argv[2]
with open(name + ".json", "w", encoding="utf-8", errors="surrogateescape") as f:
    json.dump({"name": name, "extends": "cac", "summary": summary,
               "provenance": {"tuned": False, "note": summary}}, f)
PY
}
case $case in
  preset_name_in_title)  # the name goes into the learning curve's title
    name=$'x\'\nsystem(\'touch F\')\nset title \'y'
    preset_file "$name" "s"
    "$bin" train --algo "$name.json" --max-epochs 2 --quiet --out out 2>err.txt || fail "train: $(cat err.txt)"
    [ ! -e F ] || fail "the preset's name ran a command"
    [ ! -s err.txt ] || fail "stderr: $(cat err.txt)"
    if command -v gnuplot >/dev/null; then [ -s out/learning_curve.png ] || fail "no plot"; fi ;;
  preset_path_in_fig2)  # a quote in a preset's path, which labels its trials in fig2.png
    d="a'.system('touch F').'"
    mkdir -p "$d"
    (cd "$d" && preset_file mine "s")
    "$bin" sweep --algos "cac,$d/mine.json" --dts 0.02,0.01 --trials 1 --max-epochs 2 --threads 1 \
      --quiet --out sw >/dev/null 2>err.txt || fail "sweep: $(cat err.txt)"
    [ ! -e F ] || fail "the preset's path ran a command"
    [ ! -s err.txt ] || fail "stderr: $(cat err.txt)"
    if command -v gnuplot >/dev/null; then [ -s sw/fig2.png ] || fail "no fig2.png"; fi ;;
  out_newline)  # a raw newline in --out reaches no script
    "$bin" train --max-epochs 2 --quiet --out $'a\nsystem(\'touch F\')\nb' 2>err.txt || fail "train"
    [ ! -e F ] || fail "--out ran a command"
    [ ! -s err.txt ] || fail "stderr: $(cat err.txt)" ;;
  presets_control_bytes)  # NUL and ESC in a summary are escaped on the terminal
    # (bash cannot pass a NUL in an argument: the JSON gets the summary's NUL as \u0000.)
    preset_file evil $'clear \x1b[2J\x1b]0;owned\x07 nul @NUL@ soh \x01 cr \r end'
    sed -i 's/@NUL@/\\u0000/' evil.json
    "$bin" presets evil.json >out.txt 2>&1 || fail "presets: $(cat out.txt)"
    if LC_ALL=C grep -q $'[\x01\x07\x1b\r]' out.txt; then fail "raw control bytes printed"; fi
    tr -d '\000' <out.txt | cmp -s - out.txt || fail "a raw NUL printed"
    grep -qF 'clear \x1b[2J\x1b]0;owned\x07 nul \x00 soh \x01 cr \x0d end' out.txt || fail "$(cat -v out.txt)" ;;
  compare_own_input)  # --csv naming an input is refused, with or without --overwrite
    small_sweep x; cp x/trials.csv keep.csv
    bash "$expect" 2 "--csv x/trials.csv: is one of this run's inputs" -- "$bin" compare x --csv x/trials.csv || exit 1
    bash "$expect" 2 "is one of this run's inputs" -- "$bin" compare x --csv x/trials.csv --overwrite || exit 1
    bash "$expect" 2 "is one of this run's inputs" -- "$bin" compare x --csv ./x/../x/sweep.json --overwrite || exit 1
    ln -s x/trials.csv link.csv
    bash "$expect" 2 "is one of this run's inputs" -- "$bin" compare x --csv link.csv --overwrite || exit 1
    cmp x/trials.csv keep.csv || fail "trials.csv changed" ;;
  summarize_own_input)
    small_sweep x; cp x/trials.csv keep.csv
    bash "$expect" 2 "--csv x/trials.csv: is one of this run's inputs" -- "$bin" summarize x/trials.csv --max-epochs 2 --csv x/trials.csv || exit 1
    ln x/trials.csv hard.csv
    bash "$expect" 2 "is one of this run's inputs" -- "$bin" summarize x/trials.csv --max-epochs 2 --csv hard.csv --overwrite || exit 1
    cmp x/trials.csv keep.csv || fail "trials.csv changed" ;;
  csv_exists)  # an existing file needs --overwrite; a link is written through, never replaced
    small_sweep x
    echo old >c.csv
    bash "$expect" 2 "--csv c.csv: exists; --overwrite replaces it" -- "$bin" compare x --csv c.csv || exit 1
    [ "$(cat c.csv)" = old ] || fail "c.csv changed"
    "$bin" compare x --csv c.csv --overwrite >/dev/null || fail "--overwrite"
    head -1 c.csv | grep -q '^dt,' || fail "c.csv not replaced: $(head -1 c.csv)"
    echo old >target.csv; ln -s target.csv link.csv
    "$bin" summarize x/trials.csv --max-epochs 2 --csv link.csv --overwrite >/dev/null || fail "link"
    [ -L link.csv ] || fail "the link was replaced"
    head -1 target.csv | grep -q '^dt,' || fail "the link's target not written"
    ln -s nowhere/f.csv dangling.csv
    bash "$expect" 2 "dangling.csv: a symbolic link to nothing" -- "$bin" compare x --csv dangling.csv --overwrite || exit 1
    [ ! -e nowhere ] || fail "a dangling link's target was created"
    mkdir adir
    bash "$expect" 2 "--csv adir: is a folder" -- "$bin" compare x --csv adir || exit 1 ;;
  csv_devices)  # a device or FIFO is a stream: written through, never renamed over
    small_sweep x
    "$bin" compare x --csv /dev/stdout >out.txt 2>err.txt || fail "/dev/stdout: $(cat err.txt)"
    grep -q '^dt,' out.txt || fail "no CSV on stdout"
    grep -q '^Sweeps: x' out.txt || fail "no table on stdout"
    "$bin" compare x --csv /dev/stdout | grep -q '^dt,' || fail "/dev/stdout into a pipe"
    "$bin" summarize x/trials.csv --max-epochs 2 --csv /dev/null >/dev/null || fail "/dev/null"
    bash "$expect" 1 "^cac: failure: cannot write --csv /dev/full: No space left on device$" -- "$bin" compare x --csv /dev/full || exit 1
    devices_intact
    mkfifo fifo
    bash "$expect" 1 "--csv fifo: a FIFO that nobody reads" -- timeout 20 "$bin" compare x --csv fifo || exit 1
    cat fifo >from_fifo.txt & reader=$!
    timeout 20 "$bin" compare x --csv fifo >/dev/null || fail "FIFO with a reader"
    wait $reader
    grep -q '^dt,' from_fifo.txt || fail "nothing through the FIFO"
    [ -p fifo ] || fail "the FIFO was replaced"
    devices_intact ;;
  validate_out)  # train's folder rules: an earlier report needs --overwrite
    "$bin" validate --out v >/dev/null || fail "first validate"
    bash "$expect" 2 "--out v: holds an earlier run's results \(validation.csv\); --overwrite" -- "$bin" validate --out v || exit 1
    "$bin" validate --out v --overwrite >/dev/null || fail "--overwrite" ;;
  lock_file)  # the lock is never followed through a link, nor a FIFO opened
    mkdir d; ln -s ../target d/.sweep.lock
    bash "$expect" 2 "--out d: \.sweep\.lock is a symbolic link, not the lock file" -- "$bin" train --max-epochs 2 --quiet --out d || exit 1
    [ ! -e target ] || fail "the link's target was created"
    rm d/.sweep.lock; mkfifo d/.sweep.lock
    bash "$expect" 2 "\.sweep\.lock is a device or FIFO" -- timeout 20 "$bin" validate --out d || exit 1 ;;
  lock_holder)  # the refusal names the command that holds the folder
    # A train that cannot succeed (a success needs 1000 s balanced) holds d until killed.
    "$bin" train --max-epochs 40000 --set task.success_s=1000 --quiet --out d 2>holder.err & holder=$!
    for _ in $(seq 100); do grep -q '^train ' d/.sweep.lock 2>/dev/null && break; sleep 0.1; done
    bash "$expect" 2 "--out d: another cac train \(pid $holder\) holds its lock" -- "$bin" sweep --algos cac --trials 1 --max-epochs 1 --quiet --out d
    rc=$?
    kill $holder; wait $holder
    [ $rc -eq 0 ] || exit 1 ;;
  folder_links)  # a link or FIFO under a result's name in --out is refused, its target untouched
    echo precious >precious.txt
    mkdir t; ln -s ../precious.txt t/result.json
    bash "$expect" 2 "--out t: result.json is not a regular file" -- "$bin" train --max-epochs 2 --quiet --out t --overwrite || exit 1
    small_sweep s; rm s/summary.md; ln -s ../precious.txt s/summary.md
    bash "$expect" 2 "summary.md: is a symbolic link" -- "$bin" sweep --resume --trials 3 --quiet --out s || exit 1
    [ "$(cat precious.txt)" = precious ] || fail "a link's target was written" ;;
  stale_temps)  # a killed run's temporary files go at the next run there; other files stay
    mkdir o
    for f in epochs.csv.tmp.999999999.3 config.json.tmp.999999999.0 learning_curve.png.tmp.5.png \
             notes.tmp.1 epochs.csv.tmp.mine; do echo x >"o/$f"; done
    "$bin" train --max-epochs 2 --quiet --out o || fail "train"
    for f in epochs.csv.tmp.999999999.3 config.json.tmp.999999999.0 learning_curve.png.tmp.5.png; do
      [ ! -e "o/$f" ] || fail "stale $f left"
    done
    [ -e o/notes.tmp.1 ] && [ -e o/epochs.csv.tmp.mine ] || fail "a file not the suite's was removed" ;;
  render_own_input)  # --video naming the policy it renders
    cp "$data/cartpole_policy.json" p.json
    bash "$expect" 2 "--video p.json: is one of this run's inputs" -- "$bin" render --policy p.json --video p.json --out o --quiet || exit 1
    cmp p.json "$data/cartpole_policy.json" || fail "the policy changed"
    bash "$expect" 2 "--video o/episode.csv: names a file this render writes" -- "$bin" render --trajectory "$data/render_traj.csv" --video o/episode.csv --out o --quiet || exit 1 ;;
  video_exists)  # an existing video needs --overwrite, refused before anything renders
    echo old >v.mp4
    bash "$expect" 2 "--video v.mp4: exists; --overwrite replaces it" -- "$bin" render --trajectory "$data/render_traj.csv" --video v.mp4 --out o --quiet || exit 1
    [ "$(cat v.mp4)" = old ] || fail "v.mp4 changed"
    [ ! -e o/episode.csv ] || fail "rendered before the refusal" ;;
  video_killed)  # kill -9 while the video encodes: its temporary file goes at the next render
    command -v ffmpeg >/dev/null || { echo "no ffmpeg: skipped"; exit 77; }
    # A trajectory of 60 s (the 12-row one renders in under half a second, so that the encoder
    # could start and end between two looks below, and the case skipped itself in a CI run).
    awk -F, 'NR == 1 { print; next } NR == 2 { for (k = 0; k < 3000; k++) { $1 = k * 0.02; print } }' \
      OFS=, "$data/render_traj.csv" >long.csv
    "$bin" render --trajectory long.csv --seconds 60 --fps 50 --width 320 --height 240 \
      --msaa 0 --video v.mp4 --no-frames --out o --quiet & pid=$!
    # Up to 30 s for the encoder to start: a loaded machine under the sanitizers once took
    # more than the 10 s this waited before (the case skipped in CI); a render that ends first
    # ends the wait too.
    for _ in $(seq 600); do
      ls v.mp4.tmp.* >/dev/null 2>&1 && break
      kill -0 $pid 2>/dev/null || break
      sleep 0.05
    done
    kill -9 $pid; wait $pid 2>/dev/null
    ls v.mp4.tmp.* >/dev/null 2>&1 || { echo "the render ended before the kill: skipped"; exit 77; }
    "$bin" render --trajectory "$data/render_traj.csv" --fps 5 --width 64 --height 48 --msaa 0 \
      --video v.mp4 --no-frames --out o --overwrite --quiet || fail "second render"
    ! ls v.mp4.tmp.* >/dev/null 2>&1 || fail "the killed render's temp is left: $(ls v.mp4.tmp.*)"
    [ -s v.mp4 ] || fail "no video" ;;
  *) echo "unknown case $case"; exit 2 ;;
esac
exit 0
