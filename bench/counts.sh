#!/usr/bin/env bash
# Deterministic counts of the CDEM step (issue 7), where the wall clock of a shared host is not:
# instructions, simulated last-level-cache misses and mispredicted branches per element-step, by
# function, from valgrind's cachegrind on cdem-bench (the same steps every time, on 1 thread).
# The grind time on this host moves by 20-50 % within the hour with the other tenants; these
# counts do not move at all, so a change of a few per cent shows in them.
#   bash bench/counts.sh BENCH_BINARY [MODEL [CASE]]
#   e.g. bash bench/counts.sh build/bin/cdem-bench out/plain-1080/model.h5 cases/plain-1080/case.ini
# Environment: COUNT_STEPS (timed steps, default 30; 2 warm-up steps are counted too), COUNT_LL
# (the simulated last-level cache, bytes, default 16 MiB: what one core of this EPYC sees at best).
# Prints a markdown table of the step's functions (the set-up: reading the model, the stable
# step, is left out).
# Cycles are not simulated: a mispredicted branch costs about 15-20 cycles on Zen, a miss of the
# last level ~200-300, an instruction ~0.3-0.5 at this code's IPC.
set -euo pipefail
BIN=${1:?usage: bash bench/counts.sh BENCH_BINARY [MODEL [CASE]]}
MODEL=${2:-out/plain-1080/model.h5}
CASE=${3:-cases/plain-1080/case.ini}
STEPS=${COUNT_STEPS:-30}
LL=${COUNT_LL:-16777216}
command -v valgrind >/dev/null || { echo "counts.sh: valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
[ -x "$BIN" ] || { echo "counts.sh: $BIN: not an executable" >&2; exit 1; }
[ -f "$MODEL" ] || { echo "counts.sh: $MODEL: no such model" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
valgrind --tool=cachegrind --cache-sim=yes --branch-sim=yes --LL=$LL,16,64 \
  --cachegrind-out-file="$tmp/cg.out" "$BIN" "$MODEL" --config "$CASE" --threads-list 1 \
  --steps "$STEPS" --warmup 2 --repeat 1 >"$tmp/log" 2>&1 || { tail -5 "$tmp/log" >&2; exit 1; }
# cdem-bench's first line: model=NAME elements=N block_nodes=... (the tets of the model).
tets=$(sed -n 's/^model=.* elements=\([0-9]*\) .*/\1/p' "$tmp/log" | head -1)
[ -n "$tets" ] || { echo "counts.sh: cdem-bench printed no model line (see its output)" >&2; exit 1; }
n=$(( (STEPS + 2) * tets ))
echo "| function | instructions | LL misses (read + write) | mispredicted branches |"
echo "|---|---|---|---|"
cg_annotate --show=Ir,DLmr,DLmw,Bcm,Bim "$tmp/cg.out" 2>/dev/null | sed 's/([^)]*)//g' | awk -v n="$n" '
  /^ *[0-9,]+ +[0-9,.]+ +[0-9,.]+ +[0-9,.]+ +[0-9,.]+ +(\?\?\?|.*:)/ {
    name = $0; sub(/^ *[0-9,]+ +[0-9,.]+ +[0-9,.]+ +[0-9,.]+ +[0-9,.]+ +/, "", name)
    sub(/^[^:]*:/, "", name); sub(/\(.*$/, "", name)
    if (name !~ /cdem::/ || name ~ /setup|Solver::Solver|read_|write_|estimate_dt|add_block_stiffness|erosion_bound_consts|deal_reactions/) next
    for (i = 1; i <= 5; ++i) { v[i] = $i; gsub(/[,.]/, "", v[i]) }
    ir[name] += v[1]; ll[name] += v[2] + v[3]; bm[name] += v[4] + v[5]
  }
  END {
    for (k in ir) if (ir[k] / n >= 0.5) printf "| %s | %.1f | %.3f | %.3f |\n", k, ir[k] / n, ll[k] / n, bm[k] / n
  }' | sort -t'|' -k3 -rn
echo
echo "per element-step: $((STEPS + 2)) steps x $tets tets; LL = $LL bytes; $(basename "$BIN")"
