#!/usr/bin/env bash
# docs/sweep.md's sbatch script under a real one-node Slurm on this machine: munged, slurmctld
# and slurmd from a scratch configuration (own ports, own munge socket and key, state and pid
# files under the build folder; nothing of the system's configuration is read or changed), the
# script with a one-minute --time on a sweep that outlasts it (exit 143, every finished trial
# kept), a resumed job to completion, and the result against a threaded run of the same plan.
# Usage: slurm_test.sh CAC_BIN SOURCE_DIR SCRATCH_DIR. Exit 77 (skipped) where slurm-wlm or
# munge is missing and cannot be installed (not root, no apt), or the daemons cannot start.
set -u
bin=$1; src=$2; dir=$3
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; [ -f "$dir/log/slurmctld.log" ] && tail -n 5 "$dir/log/slurmctld.log"; exit 1; }

# slurm-wlm and munge, installed where missing (Debian's packages; about 15 s).
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo -n true 2>/dev/null || skip "slurm-wlm/munge missing and no root or sudo to install them"
    sudo="sudo -n"
  fi
  command -v apt-get >/dev/null || skip "slurm-wlm/munge missing and no apt-get"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    slurm-wlm munge >/dev/null 2>&1 ||
    { $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq >/dev/null 2>&1 &&
      $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        slurm-wlm munge >/dev/null 2>&1; } || skip "apt-get could not install slurm-wlm and munge"
fi
[ "$(id -u)" -eq 0 ] || skip "the one-node cluster's daemons run as root (slurmd), and this is uid $(id -u)"
id munge >/dev/null 2>&1 || skip "no munge user (the munge package creates it)"

# The scratch cluster. Ports from the pid, so that two runs (two build folders) do not meet.
rm -rf "$dir"
mkdir -p "$dir"/{state,spool,log,out} || fail "cannot create $dir"
# munged runs as the munge user, who must reach its key and socket: in a folder of their own
# under /tmp, since the build folder may lie below one only root can enter (a mktemp -d clone).
mdir=$(mktemp -d /tmp/cac_slurm_munge.XXXXXX) || fail "cannot create a munge folder in /tmp"
mkdir -p "$mdir"/{key,sock}
chmod 755 "$mdir" "$mdir/sock"
chown munge:munge "$mdir/key" "$mdir/sock"
chmod 700 "$mdir/key"
host=$(hostname)
port=$(( 20000 + ($$ % 20000) ))
# Job ids of this run's own: Slurm's PMIx plugin keeps a folder /tmp/spmix_appdir_UID_JOB.STEP
# per step (TmpFS) and does not always remove it (its finalize logs "could not open" and leaves
# it), and a later step of the same id fails to launch on the stale one ("File exists"): two
# runs that both started at job 1 met there. From the clock and the pid, so that two runs do
# not share ids; their folders are removed at the end.
first_job=$(( 1000 + ($(date +%s) % 1000000) * 60 + $$ % 60 ))
conf=$dir/slurm.conf
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && scancel --full -u root >/dev/null 2>&1
  for p in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$mdir/key/munged.pid"; do
    [ -s "$p" ] && kill "$(cat "$p")" 2>/dev/null
  done
  sleep 1
  for p in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$mdir/key/munged.pid"; do
    [ -s "$p" ] && kill -9 "$(cat "$p")" 2>/dev/null
  done
  [ -n "${mdir:-}" ] && rm -rf "$mdir"
  rm -rf "/tmp/spmix_appdir_$(id -u)_${first_job}".* "/tmp/spmix_appdir_$(id -u)_$(( first_job + 1 ))".*
  return 0
}
trap cleanup EXIT

runuser -u munge -- mungekey --create --keyfile="$mdir/key/munge.key" >/dev/null 2>&1 ||
  skip "mungekey could not create a key"
runuser -u munge -- munged --socket="$mdir/sock/munge.socket" --key-file="$mdir/key/munge.key" \
  --pid-file="$mdir/key/munged.pid" --log-file="$mdir/key/munged.log" \
  --seed-file="$mdir/key/munged.seed" || skip "munged did not start ($mdir/key/munged.log)"
cat > "$conf" <<EOF
ClusterName=cactest
FirstJobId=$first_job
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$(( port + 1 ))
AuthType=auth/munge
AuthInfo=socket=$mdir/sock/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SlurmUser=root
SlurmdUser=root
SelectType=select/cons_tres
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
MpiDefault=none
ReturnToService=2
KillWait=10
InactiveLimit=0
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=cactest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$conf
slurmctld -f "$conf" || skip "slurmctld did not start"
slurmd -f "$conf" || skip "slurmd did not start"
for _ in $(seq 30); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 1; done
sinfo -h -o %t | grep -q idle || skip "the node did not come up idle within 30 s"
srun --mpi=list 2>&1 | grep -q pmix || skip "this Slurm has no pmix plugin"

# A plan whose trials cost a known time: swing-up episodes that mostly run to their time limit,
# 100 each. A threaded run of its first K trials is the reference (a trial's seed depends on the
# plan's seed, the learner, dt and its index only) and sizes the plan to about 300 s of the two
# ranks' time, so it outlasts the one-minute limit (enforced within about 30 s after it) even
# when the machine runs three times as fast as during the reference (a build ending beside it:
# at 200 s a suite run beside a sanitizer build ended the job before its limit).
plan=(--algos cac-swingup-gated --task swingup --dts 0.01 --max-epochs 100 --seed 5)
k=16
t0=$(date +%s.%N)
"$bin" sweep "${plan[@]}" --trials $k --threads 2 --out "$dir/out/threads" --quiet >/dev/null ||
  fail "the threaded reference run failed"
t1=$(date +%s.%N)
n=$(awk -v a="$t0" -v b="$t1" -v k=$k 'BEGIN { c = (b - a) / k; n = int(300 / c) + 1; if (n < 8 * k) n = 8 * k; print n }')
echo "slurm: reference $k trials in $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s; the plan has $n trials"

# docs/sweep.md's script, as written there, with this test's sizes: 2 tasks, one minute, the
# plan above, a scratch folder, the built binary.
script=$dir/fig2.sbatch
awk '/^An `sbatch` script/ { found = 1 } found && /^```/ { n++; next } found && n == 1 { print }' \
  "$src/docs/sweep.md" > "$script.docs"
grep -q '^#SBATCH --ntasks=64$' "$script.docs" && grep -q '^#SBATCH --time=04:00:00$' "$script.docs" &&
  grep -q 'srun --mpi=pmix cac sweep --trials 500 --out "\$HOME/fig2"' "$script.docs" ||
  fail "docs/sweep.md's sbatch script changed shape: update tests/slurm/slurm_test.sh with it"
sed -e 's/^#SBATCH --ntasks=64$/#SBATCH --ntasks=2/' -e 's/^#SBATCH --time=04:00:00$/#SBATCH --time=1/' \
    -e "s|cac sweep --trials 500 --out \"\$HOME/fig2\"|$bin sweep ${plan[*]} --trials $n --out \"$dir/out/slurm\"|" \
    -e "s|cac sweep --out \"\$HOME/fig2\"|$bin sweep --out \"$dir/out/slurm\"|" "$script.docs" > "$script"
sbatch --wait -o "$dir/out/job1.out" "$script" >/dev/null
grep -q 'DUE TO TIME LIMIT' "$dir/out/job1.out" || fail "the job was not stopped by its time limit: $(tail -n 3 "$dir/out/job1.out")"
grep -q 'tasks 0-1: Exited with exit code 143' "$dir/out/job1.out" ||
  fail "the tasks did not exit 143 at the time limit: $(tail -n 3 "$dir/out/job1.out")"
grep -q -- '--resume' "$dir/out/job1.out" && fail "the script's resume line ran after the time limit"
kept=$(( $(wc -l < "$dir/out/slurm/trials.csv") - 1 ))
[ "$kept" -gt 0 ] && [ "$kept" -lt "$n" ] || fail "the stopped job kept $kept of $n trials"
cut -d, -f1-8 "$dir/out/slurm/trials.csv" | sort > "$dir/out/kept.csv"
echo "slurm: the time limit stopped the job with $kept of $n trials kept (exit 143)"

# The documented resume, to completion; it runs only what the first job had not finished.
sbatch --wait --ntasks=2 -o "$dir/out/job2.out" --wrap "srun --mpi=pmix $bin sweep --out $dir/out/slurm --resume" \
  >/dev/null || fail "the resumed job failed: $(tail -n 3 "$dir/out/job2.out")"
grep -q "sweep: $n trials ($kept from a previous run, $(( n - kept )) run now on 2 ranks" "$dir/out/job2.out" ||
  fail "the resumed job did not keep the $kept finished trials: $(grep '^sweep:' "$dir/out/job2.out")"
[ "$(( $(wc -l < "$dir/out/slurm/trials.csv") - 1 ))" -eq "$n" ] || fail "the resumed sweep lacks trials"
cut -d, -f1-8 "$dir/out/slurm/trials.csv" > "$dir/out/final.csv"
sort "$dir/out/final.csv" | comm -23 "$dir/out/kept.csv" - | grep -q . &&
  fail "a trial kept from the stopped job changed in the resumed one"
head -n $(( k + 1 )) "$dir/out/final.csv" | cmp -s - <(cut -d, -f1-8 "$dir/out/threads/trials.csv") ||
  fail "the Slurm run's first $k trials differ from the threaded run's (bar wall_s)"
echo "slurm: resumed to $n trials; the first $k equal the threaded run's bar wall_s"
exit 0
