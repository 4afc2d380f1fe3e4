#!/usr/bin/env bash
# The benchmark of the CDEM step (issue 7): grind time by phase of plain-1080 and frc3-1080 at the
# paper's mesh size on 1 and 2 threads (and of frc2-970, the case with a million fibre nodes), and
# a scaling sweep over meshes of about 15 k, 60 k, 240 k and 0.9 M tets; writes results/bench.md.
#   bash bench/run.sh [BUILD]      BUILD: the build directory (default $BUILD or "build")
# Environment: BENCH_OUT (work files, default out/bench), BENCH_REPEAT (runs per measurement, the
# fastest is kept: default 5), BENCH_STEPS (timed steps on the paper's mesh, default 1000),
# BENCH_STEPS_FRC2 (timed steps of frc2-970, default 60: about 40 ms a step), BENCH_SWEEP=0 to
# skip the sweep, BENCH_RENDER=1 to write results/bench.md again from the last run's files in
# BENCH_OUT without timing anything (after an edit of bench/changes.md, which it ends with).
# Models are made once and reused (delete BENCH_OUT to redo).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-${BUILD:-build}}
OUT=${BENCH_OUT:-out/bench}
REPEAT=${BENCH_REPEAT:-5}
STEPS=${BENCH_STEPS:-1000}
STEPS_FRC2=${BENCH_STEPS_FRC2:-60}
SWEEP=${BENCH_SWEEP:-1}
MD=results/bench.md
# As Makefile.cases runs the cases: malloc's large blocks on transparent huge pages.
export GLIBC_TUNABLES=${GLIBC_TUNABLES:-glibc.malloc.hugetlb=1}
BIN=$BUILD/bin
mkdir -p "$OUT" results

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCDEM_BUILD_BENCH=ON >/dev/null
cmake --build "$BUILD" -j2 --target cdem-mesh cdem-build cdem-fibers cdem-run cdem-bench cdem-machine cdem-reuse >/dev/null
# The cores' cache-line round trip and the memory bandwidth (bench/cdem-machine.cpp): what the
# 2-thread figures ran on.
RENDER=${BENCH_RENDER:-0}
if [ "$RENDER" != 0 ]; then
  [ -f "$OUT/machine.txt" ] && [ -f "$OUT/run.txt" ] || { echo "run.sh: no earlier run in $OUT to render" >&2; exit 1; }
else
  "$BIN/cdem-machine" --repeat 5 --mountain >"$OUT/machine.txt"
fi
# kv FILE KEY: the value of the KEY=VALUE line (machine.txt: the machine's figures; run.txt: what
# the header reports of the run, written after the rounds).
kv() { sed -n "s/^$2=//p" "$1" | head -1; }
# pct A B: A against B in per cent, signed; ratio A B: A / B.
pct() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%+.0f %%", 100 * (a / b - 1)}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%.2f", a / b}'; }

# model NAME CASE [extra cdem-mesh options]: mesh (+ fibres) and model under $OUT/NAME.
model() {
  local name=$1 case=cases/$2/case.ini; shift 2
  local d=$OUT/$name
  mkdir -p "$d"
  if [ "$RENDER" != 0 ]; then
    [ -f "$d/model.h5" ] || { echo "run.sh: $d/model.h5 missing: nothing to render" >&2; exit 1; }
    return 0
  fi
  if [ ! -f "$d/model.h5" ]; then
    [ -f "$d/mesh.h5" ] || "$BIN/cdem-mesh" --config "$case" "$@" -o "$d/mesh.h5" >"$d/mesh.txt"
    local fib=()
    if grep -qE '^[[:space:]]*fiber-fraction' "$case"; then
      "$BIN/cdem-fibers" --config "$case" --mesh "$d/mesh.h5" -o "$d/fibers.h5" >"$d/fibers.txt"
      fib=(--fibers "$d/fibers.h5")
    fi
    "$BIN/cdem-build" "$d/mesh.h5" --config "$case" "${fib[@]}" -o "$d/model.h5" >"$d/model.txt"
  fi
}

# field FILE KEY [LINE-FILTER]: the value of KEY=VALUE on the (first matching) line.
field() { grep -E "${3:-.}" "$1" | head -1 | tr ' ' '\n' | sed -n "s/^$2=//p"; }

model plain-1080 plain-1080
model frc3-1080 frc3-1080
model frc2-970 frc2-970
# plain-1080 as the run has it later: from its state at step 50 000 (a cdem-run checkpoint, made
# once like the models; 67 % of the pairs broken, closed cracks in nearly every spring block),
# which costs more per step than the intact start. Most of the run's steps are in such states.
LATE=plain-1080-s50k
mkdir -p "$OUT/$LATE"
ln -sf ../plain-1080/model.h5 "$OUT/$LATE/model.h5"
if [ ! -f "$OUT/$LATE/state.h5" ] && [ "$RENDER" = 0 ]; then
  "$BIN/cdem-run" "$OUT/plain-1080/model.h5" --config cases/plain-1080/case.ini --threads 2 --max-steps 50000 \
    --checkpoint-every 50000 -q -o "$OUT/$LATE/run.h5" >"$OUT/$LATE/run.txt"
  mv "$OUT/$LATE/run.h5.ckpt.h5" "$OUT/$LATE/state.h5"
  rm -f "$OUT/$LATE/run.h5"
fi
# What is timed: "NAME CASE STEPS WARMUP" per model (a model's state.h5: the step starts there).
RUNS=("plain-1080 plain-1080 $STEPS 100" "$LATE plain-1080 $STEPS 100" "frc3-1080 frc3-1080 $STEPS 100"
      "frc2-970 frc2-970 $STEPS_FRC2 10")

# Sweep: the plain-1080 geometry with every element size scaled by s (tets ~ 1 / s^3). Each
# mesh is timed over steps of about the same total work (~16 M element-steps, at least 20).
# The issue's four sizes (15 k, 60 k, 240 k, 1 M: s = 1, 0.63, 0.397, 0.25) and two more, 1.26 and
# 0.8 (16 and 62 MB of arrays), on either side of where the last-level cache ends (32 MB here).
SWEEP_SCALES=(1.26 1 0.8 0.63 0.397 0.25)
SWEEP_BASE=1  # the 15 k mesh the issue's "within 20 %" compares with
SWEEP_BEYOND=0.63  # the smallest mesh of the issue's sizes whose arrays are well beyond the cache (128 MB)
# cdem-reuse's cache (one core's last level: cdem-machine --mountain's triad falls past 24-32 MB here)
# and contact zone (the projectile's 5 mm radius and a millimetre, along its path).
REUSE_CACHE_MB=32
REUSE_CONTACT_R=0.006
if [ "$SWEEP" != 0 ]; then
  for s in "${SWEEP_SCALES[@]}"; do
    name=sweep-$s
    fine=$(awk -v s="$s" 'BEGIN{printf "%.6g", 0.0055 * s}')
    coarse=$(awk -v s="$s" 'BEGIN{printf "%.6g", 0.028 * s}')
    model "$name" plain-1080 --fine-size "$fine" --coarse-size "$coarse"
    ne=$(grep -E '^tets:' "$OUT/$name/mesh.txt" | awk '{print $2}')
    steps=$(( 16000000 / ne )); [ "$steps" -lt 20 ] && steps=20
    RUNS+=("$name plain-1080 $steps 10")
  done
fi

# Every model is timed in rounds, each model once a round on 1 and then 2 threads ($REPEAT
# rounds, the fastest run of each model and thread count kept): the ratios between the models
# and the speed-ups then compare the same minutes of the host. (Timed one model after the other,
# the host's drift from minute to minute, 20 % and more, was as large as the differences the
# sweep is for, and a slow minute could take all of one model's runs.)
if [ "$RENDER" = 0 ]; then
LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
for run in "${RUNS[@]}"; do
  read -r name _ _ _ <<<"$run"
  rm -f "$OUT/$name"/round-*.txt
done
for r in $(seq "$REPEAT"); do
  for run in "${RUNS[@]}"; do
    read -r name case steps warmup <<<"$run"
    st=(); [ -f "$OUT/$name/state.h5" ] && st=(--state "$OUT/$name/state.h5")
    "$BIN/cdem-bench" "$OUT/$name/model.h5" --config "cases/$case/case.ini" --label "$name" "${st[@]}" \
      --threads-list 1,2 --steps "$steps" --warmup "$warmup" --repeat 1 | tee "$OUT/$name/round-$r.txt"
  done
done
# What the header reports of the run, kept for BENCH_RENDER.
{
  echo "date=$(date -u +%Y-%m-%d)"
  echo "load0=$LOAD0"
  echo "load1=$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "repeat=$REPEAT"
} >"$OUT/run.txt"
fi  # RENDER = 0: the timed rounds
REPEAT=$(kv "$OUT/run.txt" repeat)
# Each model's bench.txt: its header lines, then per thread count the fastest round's line.
for run in "${RUNS[@]}"; do
  read -r name _ _ _ <<<"$run"
  d=$OUT/$name
  {
    grep -vE '^threads=' "$d/round-1.txt"
    for th in 1 2; do
      grep -hE "^threads=$th " "$d"/round-*.txt | awk '{for (i = 1; i <= NF; ++i) if ($i ~ /^grind_ns=/) {split($i, a, "="); print a[2], $0}}' |
        sort -g | head -1 | cut -d' ' -f2- | sed "s/ repeat=1 / repeat=$REPEAT rounds /"
    done
  } >"$d/bench.txt"
done

# results/bench.md
{
  echo "# Grind time of the CDEM step (cdem-bench)"
  echo
  echo "Reproduce: \`make -f Makefile.cases bench\` (= \`bash bench/run.sh [BUILD]\`). To compare two builds"
  echo "on this shared host: \`bash bench/ab.sh BENCH_A BENCH_B\` (paired runs, one per core); deterministic"
  echo "counts (instructions, cache misses, mispredicted branches by function): \`bash bench/counts.sh BENCH\`."
  echo "Machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores available,"
  echo "$(free -g | awk '/Mem:/{print $2}') GB RAM; $(c++ --version | head -1); $(kv "$OUT/run.txt" date)."
  echo "The cores (cdem-machine, before the runs): a cache line's round trip between CPU 0 and CPU 1"
  echo "$(kv "$OUT/machine.txt" round_trip_ns_cpu0_cpu1) ns; memory triad $(kv "$OUT/machine.txt" triad_gbs_threads_1) GB/s on 1 thread, $(kv "$OUT/machine.txt" triad_gbs_threads_2) GB/s on 2."
  echo "The triad on 1 thread by footprint (its 3 arrays; cdem-machine --mountain):"
  echo "$(sed -n 's/^triad_gbs_threads_1_footprint_mb_\([0-9]*\)=\(.*\)/\1 MB \2/p' "$OUT/machine.txt" | paste -sd, | sed 's/,/, /g') GB/s."
  echo "(Session 15's host: 564 ns, 35 and 60 GB/s. The round trip is what a thread waits for a line the"
  echo "other core wrote, docs/model.md \"Threads\"; the 2-thread triad is the memory bandwidth the large"
  echo "meshes' 2-thread runs share. The host's vCPUs are not always the same hardware.)"
  echo "Each figure is the fastest of $REPEAT runs (the machine may be shared: the fastest run"
  echo "is the least disturbed one), timed in $REPEAT rounds of every model on 1 and then 2 threads, so"
  echo "that the speed-ups and the ratios between models compare the same stretch of the host's minutes."
  echo "ns per element-step: wall time of a phase / (steps x tets);"
  echo "the step starts from the model's initial state (impact at step 0), warm-up steps untimed;"
  echo "$LATE starts from plain-1080's state at step 50 000 (cdem-bench --state; $(field "$OUT/$LATE/bench.txt" broken_pairs start_step=) of its"
  echo "$(field "$OUT/plain-1080/bench.txt" node_pairs model=) node pairs broken), the state most of the run's steps are like."
  echo "\"output\" is the history rows and frames cdem-run's loop records (no file writes)."
  echo "Environment: GLIBC_TUNABLES=$GLIBC_TUNABLES (malloc's large blocks on transparent huge pages, as Makefile.cases runs the cases)."
  echo "\"total per target tet\": the same wall time per step of a concrete element (the rigid projectile's"
  echo "tets are never stepped)."
  echo "Load average (1, 5, 15 min) before the runs: $(kv "$OUT/run.txt" load0); after: $(kv "$OUT/run.txt" load1)"
  echo "(above 1, other processes shared the cores: 2-thread figures are then not meaningful)."
  echo
  echo "## plain-1080, frc3-1080 and frc2-970 at the paper's mesh"
  echo
  echo "frc2-970 (the cylinder, 8 720 tets and a million fibre nodes: its fibres are almost all of its step)"
  echo "shows what a fibre node costs when the fibres' arrays, 350 MB, stream from memory; frc3-1080's 155 k"
  echo "fibre nodes, 55 MB, mostly do too."
  echo
  echo "| model | tets | threads | total | elements | springs | fibres | contact | integration | output | speed-up | fibres ns/fibre node | total per target tet |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for name in plain-1080 $LATE frc3-1080 frc2-970; do
    f=$OUT/$name/bench.txt
    ne=$(field "$f" elements model=)
    t1=$(field "$f" grind_ns threads=1)
    for th in 1 2; do
      l="threads=$th "
      g=$(field "$f" grind_ns "$l")
      sp=$(ratio "$t1" "$g")
      fn=$(field "$f" fibre_ns_per_node "$l"); fn=${fn:--}
      echo "| $name | $ne | $th | $g | $(field "$f" elements "$l") | $(field "$f" springs "$l") | $(field "$f" fibres "$l") | $(field "$f" contact "$l") | $(field "$f" integration "$l") | $(field "$f" output "$l") | $sp | $fn | $(field "$f" target_grind_ns "$l") |"
    done
  done
  echo
  echo "Memory (heap bytes per element: the model as read, and what the solver adds):"
  echo
  for name in plain-1080 frc3-1080 frc2-970; do
    echo "- $name: $(grep memory_bytes_per_element "$OUT/$name/bench.txt" | cut -d' ' -f2-)"
  done
  if [ "$SWEEP" != 0 ]; then
    echo
    echo "## Scaling sweep (plain-1080 geometry, element sizes x s)"
    echo
    echo "The projectile's mesh is the same in every mesh of the sweep (its 2344 tets, rigid, are counted"
    echo "in \"tets\" but never stepped): per tet of the model the small meshes look cheaper by that share;"
    echo "\"target tets\" are the concrete elements each step computes (timed in the rounds above)."
    echo
    echo "\"vs 15 k\": against the s = $SWEEP_BASE mesh, the issue's 15 k tets. \"arrays\": the model's and the solver's heap"
    echo "(memory per element x tets), nearly all of which every step reads. Where they outgrow the"
    echo "last-level cache the triad's bandwidth halves (the mountain above), and the step's cost rises."
    echo
    echo "\"vs 54 k\" (1 thread): against the s = $SWEEP_BEYOND mesh, whose arrays are already beyond the cache: how the"
    echo "cost grows with the size once every mesh streams from memory."
    echo
    echo "| s | tets | target tets | arrays MB | steps | ns/element-step 1 thread | 2 threads | speed-up | ns/target-tet-step 1 thread | vs 15 k | vs 54 k | ns/target-tet-step 2 threads | vs 15 k | memory B/element (model + solver) |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    fb=$OUT/sweep-$SWEEP_BASE/bench.txt
    tb1=$(field "$fb" target_grind_ns threads=1); tb2=$(field "$fb" target_grind_ns threads=2)
    tz1=$(field "$OUT/sweep-$SWEEP_BEYOND/bench.txt" target_grind_ns threads=1)
    for s in "${SWEEP_SCALES[@]}"; do
      f=$OUT/sweep-$s/bench.txt
      g1=$(field "$f" grind_ns threads=1); g2=$(field "$f" grind_ns threads=2)
      t1=$(field "$f" target_grind_ns threads=1); t2=$(field "$f" target_grind_ns threads=2)
      ne=$(field "$f" elements model=); mb=$(field "$f" total memory_bytes)
      echo "| $s | $ne | $(field "$f" target_elements model=) | $(awk -v a="$ne" -v b="$mb" 'BEGIN{printf "%.0f", a * b / 1e6}') | $(field "$f" steps threads=1) | $g1 | $g2 | $(ratio "$g1" "$g2") | $t1 | $(pct "$t1" "$tb1") | $(pct "$t1" "$tz1") | $t2 | $(pct "$t2" "$tb2") | $mb |"
    done
    echo
    echo "## Reuse across steps: what each mesh allows within one core's cache (cdem-reuse, counts)"
    echo
    echo "Only running several steps on a part of the mesh while it is in the cache can take a mesh beyond"
    echo "the cache back towards the 15 k mesh's cost (bench/changes.md, sessions 18-19). An element's state at"
    echo "step n depends on its face neighbours' at n - 1, so T steps need T layers of neighbours."
    echo "cdem-reuse counts, on each mesh's face graph, with $REUSE_CACHE_MB MB of cache and each mesh's bytes per target tet:"
    echo "- \"wavefront\": breadth-first levels from the impact point, run as a pipeline (level l at step n with"
    echo "  level l - 2 at step n + 1: exact); T = 2 keeps 5 levels live. \"with contact\": level 0 is the"
    echo "  contact zone (every element with a node within ${REUSE_CONTACT_R} m of the axis along the path), which must step"
    echo "  in lockstep with the rigid projectile;"
    echo "- \"best\": the cheapest schedule that fits, T = 2-8, by an estimate from A (the 15 k mesh's cost on"
    echo "  1 thread) and B (this mesh's): the plain step (B), the wavefront with contact (A + (B - A) / T),"
    echo "  overlapped tiles of 256-65 536 tets that compute a T-layer halo again (r A + (B - A) phi / T; r: the"
    echo "  work with the halos over the work without, phi: a tile's footprint over its own tets), or split"
    echo "  tiles of the same sizes that leave their boundary \"valleys\" to a second pass, step by step"
    echo "  (A + (B - A)(1/T + f_v); f_v: the valleys' share of the element-steps). Optimistic: no copies, no"
    echo "  synchronisation, and the tiles' estimates leave the contact out."
    echo
    echo "| s | target tets | levels | largest level MB | wavefront T=2 window MB | with contact | best schedule (1 thread) | estimate ns/target-tet-step | vs 15 k |"
    echo "|---|---|---|---|---|---|---|---|---|"
    for s in "${SWEEP_SCALES[@]}"; do
      f=$OUT/sweep-$s/bench.txt
      ne=$(field "$f" elements model=); nt=$(field "$f" target_elements model=); mb=$(field "$f" total memory_bytes)
      eb=$(awk -v a="$ne" -v b="$mb" -v t="$nt" 'BEGIN{printf "%.0f", a * b / t}')
      t1=$(field "$f" target_grind_ns threads=1)
      ru=$OUT/sweep-$s/reuse.txt; rc=$OUT/sweep-$s/reuse-contact.txt
      "$BIN/cdem-reuse" "$OUT/sweep-$s/model.h5" --cache-mb "$REUSE_CACHE_MB" --element-bytes "$eb" --max-steps 2 >"$ru"
      "$BIN/cdem-reuse" "$OUT/sweep-$s/model.h5" --cache-mb "$REUSE_CACHE_MB" --element-bytes "$eb" \
        --contact-radius "$REUSE_CONTACT_R" --in-cache-ns "$tb1" --streaming-ns "$t1" >"$rc"
      best=$(kv "$rc" best_estimate_ns)
      echo "| $s | $nt | $(kv "$ru" levels) | $(kv "$ru" level_mb_max) | $(field "$ru" wavefront_T2_window_mb_max wavefront_T2) | $(field "$rc" wavefront_T2_window_mb_max wavefront_T2) | $(kv "$rc" best_schedule) | $best | $(pct "$best" "$tb1") |"
    done
  fi
  echo
  cat bench/changes.md
} >"$MD"
echo "wrote $MD"
