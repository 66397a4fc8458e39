#!/usr/bin/env bash
# seeksim set-up, build and run.
#   ./run.sh            install missing Debian packages, build, run the default demo
#                       (every scene rendered, then the closed-loop green-box search)
#   ./run.sh test       same set-up, then the whole test suite with ctest
#   ./run.sh test --sanitize
#                       the test suite built with clang, AddressSanitizer and UBSan (build-sanitize/),
#                       but for the tests in $SANITIZE_SKIP below (long sessions, process orchestration)
#   ./run.sh fuzz [S]   the sanitized build's libFuzzer targets, S seconds each (default 60)
#   ./run.sh bench ...  same set-up, then `seeksim bench ...`
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake ninja-build pkg-config ccache
  libmujoco-dev libosmesa6-dev libegl-dev libgl-dev libegl1 libgl1-mesa-dri
  libeigen3-dev libopencv-dev libpcl-dev libgtest-dev libbenchmark-dev zlib1g-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libtbb-dev gnuplot-nox
  clang libclang-rt-14-dev lld
  pybind11-dev python3-dev python3-numpy python3-pytest python3-opencv  # the Python module (scenarios/python), its tests and examples
  slurmctld slurmd slurm-client munge)  # the Slurm array test starts its own one-node cluster

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run.sh: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Ninja compiles a library's sources while the libraries it links are still being built (make
# waits for each target), and each library is compiled in batches (SEEKSIM_UNITY_BUILD): a cold
# build takes 8.5 min instead of 14 on 2 cores (docs/testing.md). A build folder that an older run.sh
# made with make is configured afresh.
fresh_if_not_ninja() {
  if [ -f "$1/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$1/CMakeCache.txt"; then
    rm -rf "$1/CMakeCache.txt" "$1/CMakeFiles"
  fi
}

build() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fresh_if_not_ninja build
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSEEKSIM_UNITY_BUILD=ON "${launcher[@]}" >/dev/null
  cmake --build build -j"$(nproc)"
}

# clang with ASan + UBSan (and coverage instrumentation for the fuzz targets) in build-sanitize/.
build_sanitized() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fresh_if_not_ninja build-sanitize
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DSEEKSIM_SANITIZE=ON -DSEEKSIM_UNITY_BUILD=ON "${launcher[@]}" >/dev/null
  cmake --build build-sanitize -j"$(nproc)"
}

# Left to the ordinary suite under the sanitizers: the five long scripted pointing sessions, and the
# tests of process orchestration (two tune workers, 25 kills of generate, the Slurm array, the model
# cache's keys), whose code runs under the sanitizers in the other session, dataset and tune tests.
# Also the tests that spend minutes rendering training or trial frames there, whose code runs under
# the sanitizers in shorter tests: the green-box test model (250 s; the model cache keys on the
# executable, so the sanitized build trains its own) with the closed loops that need it, the CPT
# counts over a dataset (117 s), a green-box experiment's trials (109 s), the CLI's interaction
# session (87 s) and its benchmark (23 s), and four loops over every real frame or sensor (24-27 s). Training stays sanitized in GreenBoxTrainingTest.SamplesAre*,
# the search in the region-search and fusion-detector tests, the session in InteractionSessionTest.Writes*.
SANITIZE_SKIP='InteractionSessionTest\.(HeatTheMug|SeededHandJitter|AnObjectDragged|PointingAtEmptySpace|PointingAway)'
SANITIZE_SKIP+='|TuningTest\.OneAndTwoWorkersGiveTheSameCsv|DatasetGenerationTest\.SurvivesTwentyFiveKills'
SANITIZE_SKIP+='|^slurm_array_test$|GreenBoxTrainingTest\.TheCacheTrainsOnceAndKeysOnTheOptions'
SANITIZE_SKIP+='|^GreenBoxTestModel\.|^GreenBoxClosedLoopTest\.|DatasetTrainingTest\.CptCountsOverADataset'
# The closed loops of compare and the ROC on the same test model (180 s each sanitized, as each trains
# it): a profile's overrides and errors stay sanitized in ComparisonTest.AProfile* and .ABadProfile*, the
# ROC's arithmetic in RocTest.TheArea*, the paper's sensors in GreenBoxTrainingTest.ThePaperProfile*.
SANITIZE_SKIP+='|ComparisonTest\.(EveryProfileRunsTheSameTrials|AModelOfTheOtherProfileIsRefused)|RocTest\.ALowerMaxProbValue'
SANITIZE_SKIP+='|GreenBoxExperimentTest\.EachTrialStandsAlone|CliTest\.InteractPrintsTheTransitions|CliTest\.BenchInteractPrints'
SANITIZE_SKIP+='|RealFrames\.(SegmentationCovers|NoPointingHand|CupboardHandles|FittedNoise)'  # 24-27 s: every real frame (or sensor) through the CLI; the other RealFrames tests read each kind
# Two more process-orchestration tests (a dataset by two local workers, 15 s; their quiet mode, 13 s),
# whose writer and merge run sanitized in the shard, resume and full-disk tests.
SANITIZE_SKIP+='|DatasetGenerationTest\.(TwoWorkersWriteTheSameBytesAsOne|QuietWorkersPrintNothing)'
# A sweep killed with its two workers (TieToParent runs sanitized in every CLI test's process).
SANITIZE_SKIP+='|WorkerProcessesTest\.WorkersDieWithTheirParent'
# Not a leak and not our code: run alone, this test's process makes clang 14's LeakSanitizer tracer
# crash at exit on a bogus dynamic-TLS range of glibc 2.36 (the test itself passes; scanning without
# TLS instead reports libraries' thread-local blocks as leaks). The shape sensor stays sanitized in the
# other ShapeSensorTest and the fusion-detector tests.
SANITIZE_SKIP+='|ShapeSensorTest\.KeypointsVerifyThePrintThroughAPlausibleHomography'
# The same tracer crash, after the test passed (with LSAN_OPTIONS=use_tls=0 it reports only glibc's
# dl-open and glib's thread-local blocks). The second look runs sanitized in NextViewTest and the
# detection experiment's tests (DetectionExperimentTest, RunVerbTest).
SANITIZE_SKIP+='|SecondLookTest\.FindsADrawerWhoseFirstViewShowsOnlyItsSide'
# The same tracer crash at exit, after the test passed, in a clean clone's build at stop 53 (under ctest
# every time; run directly, never). The label pass's cull runs sanitized in the other RendererTest tests.
SANITIZE_SKIP+='|RendererTest\.TheLabelPassCullsOnlyGeomsOutsideTheView'
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$PWD/tests/sanitizer/asan.supp"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# Each fuzz target for $1 seconds on a scratch corpus seeded from tests/fuzz/corpus/; a crash leaves
# its input in out/fuzz/<target>/ and fails the run. As many targets run at once as there are cores
# (each libFuzzer process uses one).
FUZZ_TARGETS=(scenario_yaml_fuzz template_yaml_fuzz order_json_fuzz cpt_json_fuzz trajectory_yaml_fuzz mjcf_fuzz
  model_json_fuzz dataset_json_fuzz tune_csv_fuzz frame_intrinsics_fuzz noise_preset_fuzz frame_pcd_fuzz
  frame_png_fuzz ply_model_fuzz)

fuzz_one() {
  local t=$1 seconds=$2
  local dir=out/fuzz/$t
  rm -f "$dir/status"
  mkdir -p "$dir/corpus"
  # The real frames' files seed the frame readers too, where ../shared/real is present (read in place,
  # cut to 64 KiB by libFuzzer: their headers, chunks and first rows).
  local pattern="" real=()
  case $t in
    frame_pcd_fuzz) pattern='*.pcd' ;;
    frame_png_fuzz) pattern='*.png' ;;
    frame_intrinsics_fuzz) pattern='intrinsics.xml' ;;
  esac
  if [ -n "$pattern" ] && [ -d ../shared/real ]; then
    rm -rf "$dir/real" && mkdir -p "$dir/real"
    find "$(cd ../shared/real && pwd)" -name "$pattern" -exec ln -sf {} "$dir/real/" \;
    real=(-max_len=65536 "$dir/real")
  fi
  local rc=0
  build-sanitize/fuzz/$t -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$dir/" \
    "$dir/corpus" "tests/fuzz/corpus/$t" "${real[@]}" >"$dir/fuzz.log" 2>&1 || rc=$?
  echo $rc >"$dir/status"
}

fuzz() {
  local seconds=${1:-60} failed=0 t
  for t in "${FUZZ_TARGETS[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
    fuzz_one "$t" "$seconds" &
  done
  wait
  printf '%-24s %12s %8s\n' target executions crashes
  for t in "${FUZZ_TARGETS[@]}"; do
    local dir=out/fuzz/$t runs crashes
    [ "$(cat "$dir/status" 2>/dev/null)" = 0 ] || failed=1
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/fuzz.log" | tail -1)
    crashes=$(find "$dir" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'leak-*' -o -maxdepth 1 -name 'timeout-*' | wc -l)
    printf '%-24s %12s %8s\n' "$t" "${runs:-?}" "$crashes"
  done
  [ $failed -eq 0 ] && return 0
  # CI keeps only what is printed: each failing target's error, the top of its stack and the input.
  for t in "${FUZZ_TARGETS[@]}"; do
    local dir=out/fuzz/$t
    [ "$(cat "$dir/status" 2>/dev/null)" = 0 ] && continue
    echo "run.sh: $t failed; from $dir/fuzz.log:" >&2
    grep -m1 -A24 -E '^==[0-9]+== ?ERROR|^SUMMARY|deadly signal' "$dir/fuzz.log" | cut -c1-220 >&2 || tail -20 "$dir/fuzz.log" >&2
    for f in "$dir"/crash-* "$dir"/leak-* "$dir"/timeout-*; do
      [ -f "$f" ] && { echo "input $f, as base64:" >&2; head -c 4096 "$f" | base64 -w 100 >&2; }
    done
  done
  echo "run.sh: a fuzz target found a crash; see out/fuzz/*/fuzz.log" >&2
  return 1
}

install_missing
[ "${1:-}" = "--install-only" ] && exit 0
case "${1:-demo}" in
  test)
    if [ "${2:-}" = "--sanitize" ]; then
      build_sanitized
      # Under the sanitizers the skipped tests take 23-250 s each (4x); see SANITIZE_SKIP.
      cd build-sanitize && ctest --output-on-failure -j"$(nproc)" -E "$SANITIZE_SKIP"
    else
      build
      cd build && ctest --output-on-failure -j"$(nproc)"
    fi ;;
  fuzz) build_sanitized; fuzz "${2:-60}" ;;
  demo) build; ./build/seeksim demo --out out/demo ;;
  bench) build; shift; ./build/seeksim bench "$@" ;;
  *) echo "run.sh: unknown command '$1' (use: ./run.sh, ./run.sh test [--sanitize], ./run.sh fuzz [seconds], ./run.sh bench VERB)" >&2; exit 2 ;;
esac
