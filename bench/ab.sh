#!/usr/bin/env bash
# A/B timing of two cdem-bench binaries on a shared host (issue 7): A and B run at the same time,
# one per core, and swap cores every round; each round is one cdem-bench on 1 thread. Both see
# the same minute of the host (the other tenants' load moves the grind time by 20-50 % within the
# hour: two binaries timed one after the other compare two different minutes), and each slows
# the other by the same share of the L3 and of the memory bus.
# -t (turns): A and B take turns on core 0 instead, one run at a time. For a change to a phase
# that leans on the memory bus (the fibres), two runs side by side slow each other there and hide
# the difference (session 11, bench/changes.md); taking turns, each round compares two minutes
# next to each other, and the fastest run of each is the least disturbed one.
#   bash bench/ab.sh [-t] [-r ROUNDS] [-s STEPS] BENCH_A BENCH_B [MODEL [CASE]]
#   e.g. bash bench/ab.sh -r 10 /tmp/old/cdem-bench build/bin/cdem-bench
#        bash bench/ab.sh -t -r 10 -s 100 A B out/frc3-1080/model.h5 cases/frc3-1080/case.ini
# Prints per round the total grind time (ns per element-step) of A and B and their phases, then
# the means, the ratio B/A of the means, in how many rounds B was faster, the geometric mean of
# B/A per phase (a phase the change did not touch is the control), and each one's fastest run.
# A ratio within about 3 % of 1, or B faster in about half the rounds, is no difference.
set -euo pipefail
usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
ROUNDS=8
STEPS=200
TURNS=0
while getopts "tr:s:h" o; do
  case $o in
    t) TURNS=1 ;;
    r) ROUNDS=$OPTARG ;;
    s) STEPS=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || { echo "ab.sh: need two cdem-bench binaries (bash bench/ab.sh -h)" >&2; exit 2; }
A=$1 B=$2
MODEL=${3:-out/plain-1080/model.h5}
CASE=${4:-cases/plain-1080/case.ini}
for x in "$A" "$B"; do [ -x "$x" ] || { echo "ab.sh: $x: not an executable" >&2; exit 1; }; done
[ -f "$MODEL" ] || { echo "ab.sh: $MODEL: no such model" >&2; exit 1; }
[ "$(nproc)" -ge 2 ] || { echo "ab.sh: needs 2 cores" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One line per run: the total, then the phases elements, springs, fibres, integration.
one() {  # core binary out
  taskset -c "$1" "$2" "$MODEL" --config "$CASE" --threads-list 1 --steps "$STEPS" --warmup 30 --repeat 2 2>&1 |
    sed -n 's/^threads=1 .* grind_ns=\([0-9.]*\) elements=\([0-9.]*\) springs=\([0-9.]*\) fibres=\([0-9.]*\) contact=[0-9.]* integration=\([0-9.]*\) .*/\1 \2 \3 \4 \5/p' >>"$3"
}
for r in $(seq "$ROUNDS"); do
  if [ $((r % 2)) = 1 ]; then ca=0 cb=1; else ca=1 cb=0; fi
  if [ "$TURNS" = 1 ] && [ $((r % 2)) = 1 ]; then
    one 0 "$A" "$tmp/a"
    one 0 "$B" "$tmp/b"
  elif [ "$TURNS" = 1 ]; then  # the other order every other round (a host speeding up or slowing down)
    one 0 "$B" "$tmp/b"
    one 0 "$A" "$tmp/a"
  else
    one $ca "$A" "$tmp/a" & one $cb "$B" "$tmp/b" & wait
  fi
  echo "round $r: A $(tail -1 "$tmp/a" | cut -d' ' -f1) B $(tail -1 "$tmp/b" | cut -d' ' -f1) ns per element-step" \
    "(elements, springs, fibres, integration: A $(tail -1 "$tmp/a" | cut -d' ' -f2-), B $(tail -1 "$tmp/b" | cut -d' ' -f2-))"
done
# The geometric mean of B/A per phase: a phase whose code the change left alone is the control
# (its ratio is what the two cores and the host did to the pair; session 10, bench/changes.md).
paste -d' ' "$tmp/a" "$tmp/b" | awk '{a += $1; b += $6; n++; w += ($6 < $1)
    for (k = 1; k <= 5; ++k) if ($k > 0 && $(k + 5) > 0) { lr[k] += log($(k + 5) / $k); m[k]++ } }
  END { if (n == 0) { print "ab.sh: no timings (did cdem-bench run?)"; exit 1 }
        printf "A mean %.1f, B mean %.1f ns per element-step; B/A %.3f; B faster in %d of %d rounds\n", a / n, b / n, b / a, w, n
        split("total elements springs fibres integration", name, " ")
        printf "B/A, geometric mean over the rounds:"
        for (k = 1; k <= 5; ++k) if (m[k] > 0) printf " %s %.3f", name[k], exp(lr[k] / m[k])
        printf "\n" }'
# The fastest run of each (total, then the phases): the least disturbed minute.
for x in a b; do
  sort -g "$tmp/$x" | head -1 | awk -v x="$(echo $x | tr ab AB)" '{printf "%s fastest: total %s (elements %s, springs %s, fibres %s, integration %s)\n", x, $1, $2, $3, $4, $5}'
done
