#!/usr/bin/env bash
# The table of results/rounding.md from runs of one model: depth at 0.1, 0.4, 1.0 and 1.17 ms and
# at the stop, why and when it stopped, steps, broken springs, eroded elements, energy error; then
# the mean and standard deviation over the runs of the depth at the stop.
#   bash scripts/rounding_table.sh RUN_DIR...   (each with run.txt and depth.csv: cdem-run, cdem-history)
# e.g. bash scripts/rounding_table.sh out/plain-1080 out/rounding/dt-minus out/rounding/dt-plus
set -euo pipefail
if [ $# -lt 1 ] || [ "$1" = -h ] || [ "$1" = --help ]; then sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; [ $# -ge 1 ]; exit; fi
for d in "$@"; do
  for f in run.txt depth.csv; do
    [ -f "$d/$f" ] || { echo "rounding_table: $d/$f: no such file" >&2; exit 1; }
  done
done
key() { sed -n "s/^$2: *//p" "$1/run.txt" | head -1; }
# depth (mm) at the first history row at or after time $2 (s); "-" if the run stopped before.
at() { awk -F, -v t="$2" 'NR > 1 && $1 >= t { printf "%.2f", 1000 * $2; found = 1; exit } END { if (!found) printf "-" }' "$1/depth.csv"; }
echo "| run | depth at 0.1 ms | 0.4 ms | 1.0 ms | 1.17 ms | at the stop | stop | at | steps | broken springs | eroded elements | energy error |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for d in "$@"; do
  printf "| %s | %s mm | %s | %s | %s | **%s mm** | %s | %.3f ms | %s | %s | %s | %.2f %% |\n" "$d" \
    "$(at "$d" 1e-4)" "$(at "$d" 4e-4)" "$(at "$d" 1e-3)" "$(at "$d" 1.17e-3)" "$(key "$d" depth_mm)" "$(key "$d" stop)" \
    "$(awk -v t="$(key "$d" time_s)" 'BEGIN { print 1000 * t }')" "$(key "$d" steps)" \
    "$(key "$d" broken_springs)" "$(key "$d" eroded_elements)" "$(awk -v e="$(key "$d" energy_error)" 'BEGIN { print 100 * e }')"
done
for d in "$@"; do key "$d" depth_mm; done | awk '{ s += $1; q += $1 * $1; n++ }
  END { m = s / n; sd = n > 1 ? sqrt((q - n * m * m) / (n - 1)) : 0;
        printf "\nDepth at the stop over the %d runs: mean %.1f mm, standard deviation %.1f mm (%.1f %%).\n", n, m, sd, 100 * sd / m }'
