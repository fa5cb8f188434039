#!/usr/bin/env bash
# Runs one fuzz target for SECONDS on its seed corpus (fuzz/corpus/KIND) plus a working corpus
# and crash folder under the build dir; prints libFuzzer's final "Done N runs in S seconds" line.
# Usage: fuzz/run.sh csg|csgb|json|fcstd SECONDS [BUILD_DIR]   (build first with fuzz/build.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
kind="$1"; seconds="$2"; build="${3:-$root/build-fuzz}"
bin="$build/bin/${kind}_reader_fuzz"
[ -x "$bin" ] || { echo "fuzz/run.sh: $bin is not built (fuzz/build.sh)" >&2; exit 2; }
work="$build/fuzz-work/$kind"
mkdir -p "$work/corpus" "$work/crashes"
# -jobs=1 -workers=1: one fuzzing process beside the shared machine's other work; libFuzzer then
# logs to fuzz-0.log in the current directory, so run from the work folder (the parent process
# only repeats that log at the end: parent.log).
# -timeout=10: an input taking longer is a hang and is reported as one.
# -max_len=16384: the seeds are small; bigger inputs mostly slow the search down.
cd "$work"
rc=0
rm -f fuzz-0.log
# FUZZ_FLAGS adds libFuzzer flags, e.g. "-fork=1 -ignore_crashes=1" to keep going past a known
# crash (then use it instead of -jobs: FUZZ_MODE="").
nice -n 10 "$bin" ${FUZZ_MODE--jobs=1 -workers=1} ${FUZZ_FLAGS:-} -max_total_time="$seconds" -timeout=10 -max_len=16384 \
  -print_final_stats=1 -artifact_prefix="$work/crashes/" "$work/corpus" "$root/fuzz/corpus/$kind" >"$work/parent.log" 2>&1 || rc=$?
log=fuzz-0.log
[ -f "$log" ] || log=parent.log
echo "$kind: $(grep -E "^Done [0-9]+ runs|^#[0-9]+.*DONE" "$log" | tail -1)"
# With -jobs the parent exits 0 even when its job crashed: the log says so.
if [ $rc -eq 0 ] && grep -qE "^SUMMARY: |deadly signal|^==[0-9]+==ERROR" "$log"; then rc=1; fi
if [ $rc -ne 0 ]; then
  echo "fuzz/run.sh: $kind failed (rc $rc); the input is in $work/crashes/, the log in $work/fuzz-0.log" >&2
  grep -E -A3 "^==[0-9]+==ERROR|^SUMMARY|terminate called|what\(\)" "$log" | head -40 >&2
fi
exit $rc
