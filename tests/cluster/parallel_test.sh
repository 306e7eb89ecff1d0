#!/usr/bin/env bash
# `experiment plan --scheduler parallel`: the edge-cases experiment (--fast) through GNU parallel on 2 workers
# must give byte for byte the report.md and results.csv of `experiment run`; run again, every job is skipped
# (resumable) and the report is unchanged; with one job file deleted, only that job runs again.
# Usage: parallel_test.sh EUROSIM_BINARY
set -euo pipefail
bin=$(realpath "$1")
. "$(dirname "$0")/../install/common.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed (Debian package parallel)"
parallel --version 2>/dev/null | head -1 | grep -q "GNU parallel" || skip "parallel is not GNU parallel"
cd "$scratch"

step "reference: eurosim experiment run edge-cases --fast"
"$bin" experiment run edge-cases --fast --out ref >ref.log 2>&1 || { cat ref.log; fail "experiment run"; }

step "eurosim experiment plan edge-cases --fast --scheduler parallel --out par"
"$bin" experiment plan edge-cases --fast --scheduler parallel --out par | tee plan.txt
[ -x par/parallel/run.sh ] || fail "no executable par/parallel/run.sh"
jobs=$(wc -l <par/parallel/jobs.txt)
[ "$jobs" -eq 12 ] || fail "jobs.txt has $jobs lines, expected 12 (4 variants x 3 runs)"
grep -q -- "--job 11 *$" par/parallel/jobs.txt || fail "jobs.txt does not end with job 11"

step "JOBS=2 bash par/parallel/run.sh (GNU parallel, 2 workers)"
EUROSIM=$bin JOBS=2 bash par/parallel/run.sh </dev/null >run.log 2>&1 || { cat run.log; fail "run.sh"; }
# The job log: one line per job, every exit value 0.
[ "$(tail -n +2 par/parallel/joblog | awk '$7 == 0' | wc -l)" -eq 12 ] || { cat par/parallel/joblog; fail "not 12 jobs with exit 0"; }
for f in report.md results.csv; do cmp "par/$f" "ref/$f" || fail "$f differs from experiment run's"; done
echo "12 jobs on 2 workers, merged: report.md and results.csv identical to experiment run's"

step "run again: every job is skipped, the same report"
EUROSIM=$bin JOBS=2 bash par/parallel/run.sh </dev/null >again.log 2>&1 || { cat again.log; fail "run.sh again"; }
[ "$(grep -c "1 of 1 jobs already done" again.log)" -eq 12 ] || { cat again.log; fail "not every job was skipped"; }
for f in report.md results.csv; do cmp "par/$f" "ref/$f" || fail "$f changed on the second run"; done
echo "12 of 12 jobs skipped, report unchanged"

step "one job file deleted: only that job runs again"
victim=$(ls par/jobs/*.json | sed -n 5p)
rm "$victim"
EUROSIM=$bin JOBS=2 bash par/parallel/run.sh </dev/null >resume.log 2>&1 || { cat resume.log; fail "run.sh after a deletion"; }
[ "$(grep -c "0 of 1 jobs already done" resume.log)" -eq 1 ] || { cat resume.log; fail "expected exactly one job to run"; }
[ -f "$victim" ] || fail "the deleted job file was not written again"
for f in report.md results.csv; do cmp "par/$f" "ref/$f" || fail "$f differs after the resumed run"; done
echo "1 job ran again ($(basename "$victim")), report identical"
echo "parallel test passed"
