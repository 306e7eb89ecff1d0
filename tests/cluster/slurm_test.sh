#!/usr/bin/env bash
# `experiment plan --scheduler slurm` on a real scheduler: this script starts a single-node Slurm cluster
# (Debian's slurm-wlm and munge: munged, slurmctld and slurmd, as root, every file in a scratch folder, ports
# the OS picked as free) and tears it down at the end. The edge-cases experiment (--fast) runs as an array job
# of 12 tasks, the merge as a job that depends on it; the report.md and results.csv must be byte for byte
# those of `experiment run`, every task and the merge COMPLETED, and the merge started after the last task
# ended. When the cluster cannot start here, the test says why and fails (it is skipped only without root or
# without the packages).
# Usage: slurm_test.sh EUROSIM_BINARY
set -euo pipefail
bin=$(realpath "$1")
. "$(dirname "$0")/../install/common.sh"
[ "$(id -u)" -eq 0 ] || skip "starting slurmctld, slurmd and munged needs root"
for p in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$p" >/dev/null || skip "$p is missing (Debian packages slurm-wlm and munge)"
done
S=$scratch/slurm
mkdir -p "$S"/{munge,state,spool,log}
chmod 700 "$S/munge"

step "munged (its own key and socket)"
mungekey --create --keyfile="$S/munge/munge.key" --force >/dev/null
# Every daemon runs in the foreground as a child of this script, which stops and reaps it at the end.
stop() { kill "$1" 2>/dev/null && wait "$1" 2>/dev/null; }
munged --foreground --key-file="$S/munge/munge.key" --socket="$S/munge/socket" --pid-file="$S/munge/munged.pid" \
       --seed-file="$S/munge/seed" --log-file="$S/munge/munged.log" --force >"$S/munge/munged.out" 2>&1 &
munged_pid=$!
on_exit 'stop $munged_pid'
for _ in $(seq 20); do [ -S "$S/munge/socket" ] && break; sleep 0.25; done
munge -S "$S/munge/socket" -n | unmunge -S "$S/munge/socket" >/dev/null ||
  { cat "$S/munge/munged.log" 2>/dev/null; fail "munged does not start: it cannot encode and decode a credential"; }

step "slurmctld and slurmd (one node, 2 CPUs)"
node=$(hostname -s)
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])' 2>/dev/null || echo "")
[ -n "${ctld_port:-}" ] || fail "cannot find two free ports (python3 is needed to ask the OS)"
cat >"$S/slurm.conf" <<CONF
ClusterName=eurosimtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$S/munge/socket
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=eurosim Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$S/slurm.conf
show_logs() { for f in "$S"/log/* "$S"/munge/munged.log; do echo "--- $f"; tail -n 15 "$f" 2>/dev/null; done; }
slurmctld -D -f "$SLURM_CONF" >"$S/log/slurmctld.out" 2>&1 &
ctld_pid=$!
on_exit 'stop $ctld_pid'
slurmd -D -f "$SLURM_CONF" -N "$node" >"$S/log/slurmd.out" 2>&1 &
slurmd_pid=$!
on_exit 'scancel --quiet --user=root 2>/dev/null; stop $slurmd_pid'
for _ in $(seq 60); do
  [ "$(sinfo -h -n "$node" -o %T 2>/dev/null)" = idle ] && break
  kill -0 $ctld_pid 2>/dev/null || { show_logs; cat "$S/log/slurmctld.out"; fail "slurmctld exited"; }
  kill -0 $slurmd_pid 2>/dev/null || { show_logs; cat "$S/log/slurmd.out"; fail "slurmd exited"; }
  sleep 1
done
[ "$(sinfo -h -n "$node" -o %T 2>/dev/null)" = idle ] || { sinfo; show_logs; fail "the node did not become idle in 60 s"; }
sinfo

step "reference: eurosim experiment run edge-cases --fast"
cd "$scratch"
"$bin" experiment run edge-cases --fast --out ref >ref.log 2>&1 || { cat ref.log; fail "experiment run"; }

step "eurosim experiment plan edge-cases --fast --scheduler slurm --out run; bash run/slurm/submit.sh"
"$bin" experiment plan edge-cases --fast --scheduler slurm --out run >plan.txt || { cat plan.txt; fail "plan"; }
grep -q '^#SBATCH --array=0-11$' run/slurm/edge-cases.array.sbatch || fail "the array script does not cover jobs 0-11"
EUROSIM=$bin bash run/slurm/submit.sh | tee submit.txt
array=$(sed -n 's/.*array job \([0-9]*\).*/\1/p' submit.txt)
merge=$(sed -n 's/.*merge job \([0-9]*\).*/\1/p' submit.txt)
[ -n "$array" ] && [ -n "$merge" ] || fail "submit.sh printed no job ids"
scontrol show job "$merge" | grep -q "Dependency=afterok:${array}" || fail "the merge does not depend on the array"

state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
for _ in $(seq 240); do
  s=$(state "$merge")
  case $s in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL) break ;; esac
  if scontrol show job "$merge" | grep -q DependencyNeverSatisfied; then break; fi
  sleep 1
done
echo "merge job $merge: $(state "$merge")"
[ "$(state "$merge")" = COMPLETED ] || { squeue; cat run/slurm/logs/* 2>/dev/null | tail -20; show_logs; fail "the merge job did not complete"; }

step "every task COMPLETED, the merge after the last one, the report as experiment run's"
tasks=$(scontrol show job "$array" | grep -c "JobState=COMPLETED")
[ "$tasks" -eq 12 ] || { scontrol show job "$array" | grep JobState; fail "$tasks of 12 array tasks COMPLETED"; }
last_end=$(scontrol show job "$array" | sed -n 's/.*EndTime=\([0-9T:-]*\).*/\1/p' | sort | tail -1)
merge_start=$(scontrol show job "$merge" | sed -n 's/.*StartTime=\([0-9T:-]*\).*/\1/p' | head -1)
[[ ! "$merge_start" < "$last_end" ]] || fail "the merge started ($merge_start) before the last task ended ($last_end)"
[ "$(ls run/jobs/*.json | wc -l)" -eq 12 ] || fail "not 12 job files"
[ "$(ls run/slurm/logs/edge-cases-*_*.out | wc -l)" -eq 12 ] || fail "not 12 task logs"
for f in report.md results.csv; do cmp "run/$f" "ref/$f" || fail "$f differs from experiment run's"; done
echo "12 tasks COMPLETED (last ended $last_end), merge started $merge_start"
echo "report.md and results.csv identical to experiment run's"
echo "slurm test passed"
