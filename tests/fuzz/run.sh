#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer targets (clang-14, ASan + UBSan; STREAK_FUZZ=ON) in a build directory of
# their own and runs each for SECONDS over its seed corpus (tests/fuzz/corpus/<target>, only
# read) and what earlier runs found (OUT/<target>/corpus, grown by every run). Prints the
# executions of each target and whether it crashed; exits 1 if any did, with the input that did it
# in OUT/<target>/ (reproduce: build-fuzz/tests/fuzz/fuzz_<target> OUT/<target>/crash-...).
#   bash tests/fuzz/run.sh [SECONDS] [TARGET ...]    SECONDS per target, default 20
# Environment: STREAK_FUZZ_BUILD_DIR (default build-fuzz), STREAK_FUZZ_OUT (BUILD_DIR/fuzz-out),
# STREAK_FUZZ_ARGS (more libFuzzer flags, e.g. "-jobs=2 -workers=2").
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${STREAK_FUZZ_BUILD_DIR:-$root/build-fuzz}
out=${STREAK_FUZZ_OUT:-$build/fuzz-out}
seconds=${1:-20}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(event_log raw_routine gz_file wire)

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release \
  -DSTREAK_FUZZ=ON -DSTREAK_BUILD_TESTS=OFF -DSTREAK_BUILD_BENCH=OFF -DSTREAK_WERROR=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

# The file targets write every input to TMPDIR: in memory it is 3 times faster than on disk.
[ -d /dev/shm ] && [ -w /dev/shm ] && export TMPDIR=/dev/shm

crashed=0
for target in "${targets[@]}"; do
  work=$out/$target
  mkdir -p "$work/corpus"
  rm -f "$work"/fuzz-*.log "$work"/log
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$work/")
  [ -f "$root/tests/fuzz/dict/$target.dict" ] && args+=(-dict="$root/tests/fuzz/dict/$target.dict")
  rc=0
  # In OUT/<target>: -jobs writes its workers' fuzz-N.log to the working directory.
  # shellcheck disable=SC2086  # STREAK_FUZZ_ARGS is a list of flags
  (cd "$work" && "$build/tests/fuzz/fuzz_$target" "${args[@]}" ${STREAK_FUZZ_ARGS:-} corpus \
    "$root/tests/fuzz/corpus/$target" >log 2>&1) || rc=$?
  # With -jobs the main log repeats the workers' logs: count those alone when there are any.
  logs=("$work"/fuzz-*.log)
  [ -e "${logs[0]}" ] || logs=("$work/log")
  executions=$( { grep -ho 'stat::number_of_executed_units: [0-9]*' "${logs[@]}" || true; } |
                 awk '{n += $2} END {print n + 0}')
  if [ "$rc" -eq 0 ]; then
    printf 'fuzz %-12s %12s executions in %s s, corpus %s inputs: no crash\n' "$target" \
      "$executions" "$seconds" "$(ls "$work/corpus" | wc -l)"
  else
    crashed=1
    printf 'fuzz %-12s %12s executions: CRASH (rc %s), see %s/log\n' "$target" "$executions" \
      "$rc" "$work"
    grep -E '^==[0-9]+==ERROR|runtime error|fuzz check failed|^SUMMARY|Test unit written' \
      "$work/log" | head -n 8 || true
  fi
done
exit "$crashed"
