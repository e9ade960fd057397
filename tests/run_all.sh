#!/usr/bin/env bash
# make test after the stage programs are built: the C++ tests' build (the
# target test-programs: all ctest runs, not the benchmarks) and
# ctest (but the label long) run in the background, into BUILD/ctest.log,
# while pytest of the ci profile, which needs only the programs, runs in
# front; the two fill each other's idle core. The log is printed when both
# are done; the exit status is 0 only if both passed. The C++ tests' build
# runs at a lower priority: pytest's ci workflow keeps both cores while it
# runs, and ctest comes later, beside pytest's serial tests, instead of ending
# first and leaving a core idle. ctest itself runs at the normal priority:
# niced too it gained nothing (docs/PERFORMANCE.md, "make test's build").
#   bash tests/run_all.sh BUILD JOBS PYTHON
set -u
build=${1:-build} jobs=${2:-2} python=${3:-/usr/bin/python3}
log="$build/ctest.log"
(nice -n 10 cmake --build "$build" -j"$jobs" --target test-programs && ctest --test-dir "$build" --output-on-failure -j"$jobs" -LE long) >"$log" 2>&1 &
cpp=$!
"$python" -m pytest -q tests/workflow
workflow=$?
echo "waiting for the C++ build and ctest ($log) ..."
wait "$cpp"
cpp_status=$?
echo "---- C++ tests: build and ctest -LE long ($log) ----"
cat "$log"
echo "make test: ctest $([ $cpp_status = 0 ] && echo passed || echo "FAILED ($cpp_status)"), pytest $([ $workflow = 0 ] && echo passed || echo "FAILED ($workflow)")"
[ "$cpp_status" = 0 ] && [ "$workflow" = 0 ]
