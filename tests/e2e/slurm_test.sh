#!/usr/bin/env bash
# The fleet on a Slurm cluster: starts a single-node cluster (slurmctld and
# slurmd in a temporary folder, no munge: auth/none), runs a fleet of 102
# boats (the sample fleet's, hulls scaled: varied_fleet.sh) with
#   salloc -n 2 make -f Makefile.fleet -j2 RUN='srun -n1 -c1 --exact'
# and checks that every stage file was made by its own job step and that
# every output is byte for byte the local run's.
# Exits 77 (skipped) without Slurm or root.
# Usage: slurm_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1
build=$2
command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v salloc >/dev/null ||
  { echo "SKIP: Slurm is not installed (slurmctld, slurmd, salloc)"; exit 77; }
[ "$(id -u)" -eq 0 ] || { echo "SKIP: starting a test cluster needs root"; exit 77; }
work=$(mktemp -d)
. "$src/tests/e2e/lib.sh"
host=$(hostname -s)
base=$((20000 + $$ % 20000))
mkdir -p "$work/spool" "$work/state"
cat > "$work/slurm.conf" <<CONF
ClusterName=orctest
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D >"$work/ctld.out" 2>&1 &
ctld=$!
slurmd -D >"$work/d.out" 2>&1 &
d=$!
trap 'kill $ctld $d 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 50); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %t | grep -q idle || { cat "$work/ctld.out" "$work/d.out" >&2; fail "the test cluster did not come up"; }

boats=102
bash "$src/tests/e2e/varied_fleet.sh" "$src" "$build/bin" "$work/fleet" "$boats" || fail "the fleet was not made"
make -f "$src/Makefile.fleet" FLEET="$work/fleet" BUILD="$build" OUT="$work/local" -j2 >"$work/stdout" 2>"$work/stderr" ||
  { cat "$work/stderr" >&2; fail "the fleet failed locally"; }
timeout 1200 salloc -n 2 make -f "$src/Makefile.fleet" FLEET="$work/fleet" BUILD="$build" OUT="$work/out" -j2 \
  RUN='srun -n1 -c1 --exact' >"$work/stdout" 2>"$work/stderr" ||
  { cat "$work/stdout" "$work/stderr" >&2; fail "the fleet failed on Slurm"; }
# The stage files (OUT/.make/rules.pb, the rules converted once, is made by
# make itself, not by a job step).
made=$(find "$work/out" -name '*.pb' ! -path '*/.make/*' | wc -l)
steps=$(grep -c "launch task StepId=" "$work/slurmd.log")
[ "$made" -ge $((boats * 3)) ] || fail "$made stage files for $boats boats"
[ "$steps" -eq "$made" ] || fail "$made stage files but $steps job steps"
expect_in "$work/out/summary.txt" "$boats boats, 0 failed stages"
# Byte for byte the local run: every stage file and the summary.
(cd "$work/local" && find . -name '*.pb' -o -name summary.txt | sort) > "$work/local.list"
(cd "$work/out" && find . -name '*.pb' -o -name summary.txt | sort) > "$work/slurm.list"
cmp -s "$work/local.list" "$work/slurm.list" || fail "the runs made different files: $(diff "$work/local.list" "$work/slurm.list" | head)"
while read -r f; do
  cmp -s "$work/local/$f" "$work/out/$f" || fail "$f differs between the local and the Slurm run"
done < "$work/local.list"
echo "slurm: $made stage files of $boats boats made by $steps job steps, identical to the local run"
