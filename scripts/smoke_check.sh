#!/usr/bin/env bash
# Checks the outputs of `make -f Makefile.cases smoke`, stage by stage, for every smoke case:
# that each file exists and is sane (mesh has tets; fibres were placed; the model has the
# projectile's kinetic energy; the run did not go unstable and the projectile moved into the
# target; the history has rows and a growing depth; cracks were found; the Weibull fit converged;
# the figures are PNGs; the report has its sections and no unfilled number where ours belong).
#   bash scripts/smoke_check.sh OUT BIN REPORT CASE... -- ENSEMBLE...
# Prints one line per check and "N passed, N failed"; exits 1 if any failed.
set -uo pipefail
out=$1 bin=$2 report=$3
shift 3
singles=() ensembles=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do singles+=("$1"); shift; done
[ $# -gt 0 ] && shift
ensembles=("$@")

passed=0 failed=0
ok() { passed=$((passed + 1)); echo "ok    $1"; }
bad() { failed=$((failed + 1)); echo "FAIL  $1"; }
check() {  # check DESCRIPTION COMMAND...
  local what=$1; shift
  if "$@" > /dev/null 2>&1; then ok "$what"; else bad "$what"; fi
}
# The value of KEY in cdem-info's `key: value` summary of FILE (empty if absent).
info() { "$bin/cdem-info" "$1" 2> /dev/null | sed -n "s/^$2: //p" | head -1; }
# The value of KEY in a `key = value` or `key: value` text file.
kv() { sed -n "s/^$2 = //p; s/^$2: //p" "$1" 2> /dev/null | head -1; }
# awk tests on numbers: gt A B, ge A B.
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 > b + 0 && a == a + 0) }'; }
png() { [ -s "$1" ] && head -c 8 "$1" | od -An -c | grep -q 'P   N   G'; }
has_fibres() { grep -qE '^[[:space:]]*fiber-fraction' "cases/$1/case.ini"; }

check_mesh() {  # DIR CASE
  local m=$1/mesh.h5
  check "$2: mesh.h5 is a mesh" test "$(info "$m" kind)" = mesh
  gt "$(info "$m" target_tets)" 0 && gt "$(info "$m" projectile_tets)" 0 &&
    ok "$2: mesh of $(info "$m" target_tets) target and $(info "$m" projectile_tets) projectile tets" ||
    bad "$2: target and projectile tets"
}

check_sample() {  # DIR NAME CASE
  local d=$1 n=$2 c=$3
  if has_fibres "$c"; then
    gt "$(info "$d/fibers.h5" fibers)" 0 && ok "$n: fibres placed ($(info "$d/fibers.h5" fibers))" || bad "$n: fibres placed"
  fi
  gt "$(info "$d/model.h5" mass_projectile_kg)" 0 && ok "$n: model has the projectile" || bad "$n: model has the projectile"
  local status depth steps
  status=$(info "$d/run.h5" status) depth=$(info "$d/run.h5" depth_mm) steps=$(info "$d/run.h5" steps)
  [ "$status" = complete ] && ok "$n: run complete ($(info "$d/run.h5" stop_reason), $steps steps)" || bad "$n: run status '$status'"
  gt "$depth" 0 && ok "$n: projectile moved into the target ($depth mm)" || bad "$n: depth_mm '$depth'"
  [ ! -e "$d/run.h5.ckpt.h5" ] && ok "$n: no checkpoint left after the finished run" || bad "$n: run.h5.ckpt.h5 left behind"
  if has_fibres "$c"; then
    local rel
    rel=$(info "$d/run.h5" fibers_released)
    [ -n "$rel" ] && ok "$n: fibre counts (pulled out $(info "$d/run.h5" fibers_pulled_out), broken $(info "$d/run.h5" fiber_segments_broken), released $rel)" || bad "$n: fibre counts in the run summary"
  fi
  local rows last
  rows=$(($(wc -l < "$d/depth.csv" 2> /dev/null || echo 1) - 1))
  last=$(tail -1 "$d/depth.csv" 2> /dev/null | cut -d, -f2)
  gt "$rows" 2 && gt "$last" 0 && ok "$n: depth.csv has $rows rows, last depth $last m" || bad "$n: depth.csv"
  local faces
  faces=$(info "$d/cracks.h5" crack_faces)
  gt "$faces" 0 && ok "$n: cracks found ($faces faces)" || bad "$n: crack_faces '$faces'"
  gt "$(info "$d/cracks.h5" largest_main_crack_area_m2)" 0 && ok "$n: a main crack" || bad "$n: no main crack"
}

check_stats() {  # FILE NAME
  local s
  s=$(kv "$1" fit_status)
  case "$s" in converged*) ok "$2: Weibull fit $s (k $(kv "$1" k), lambda $(kv "$1" lambda))" ;;
    *) bad "$2: Weibull fit '$s'" ;; esac
  gt "$(kv "$1" E_tilde)" 0 && ok "$2: E~ = $(kv "$1" E_tilde)" || bad "$2: E~"
}

for c in "${singles[@]}"; do
  d=$out/$c
  check_mesh "$d" "$c"
  check_sample "$d" "$c" "$c"
  check_stats "$d/stats.txt" "$c"
  for f in depth crack_map crater fig16 fig17 main_cracks main_crack_surfaces; do
    png "$d/$f.png" || { bad "$c: $f.png"; continue; }
  done
  ok "$c: figures are PNGs"
done

for e in "${ensembles[@]}"; do
  d=$out/$e
  check_mesh "$d" "$e"
  seeds=$(sed -n 's/^ensemble-seeds[[:space:]]*=[[:space:]]*\([0-9 ]*\).*/\1/p' "cases/$e/case.ini")
  files=0 fibres=()
  for s in $seeds; do
    check_sample "$d/s$s" "$e/s$s" "$e"
    fibres+=("$(info "$d/s$s/fibers.h5" seed)")
    files=$((files + 1))
  done
  # Sample 1 is the single case's run when the models match (reuse-run, Makefile.cases).
  reuse=$(kv "cases/$e/case.ini" reuse-run | sed 's/[[:space:]]*;.*//')
  if [ -n "$reuse" ]; then
    cmp -s "$d/s1/run.h5" "$out/$reuse/run.h5" && ok "$e: sample 1 is $reuse's run" || bad "$e: sample 1 is not $reuse's run"
  fi
  # The samples share the mesh and differ in their fibres' seed.
  uniq=$(printf '%s\n' "${fibres[@]}" | sort -u | wc -l)
  [ "$uniq" -eq "$files" ] && ok "$e: $files samples with distinct fibre seeds" || bad "$e: fibre seeds ${fibres[*]}"
  [ "$(kv "$d/stats.txt" files)" = "$files" ] && ok "$e: stats over $files samples" || bad "$e: stats files"
  check_stats "$d/stats.txt" "$e"
  png "$d/fig16.png" && png "$d/fig17.png" && ok "$e: figures are PNGs" || bad "$e: figures"
done

# scripts/rounding_table.sh (make rounding's table) on the single cases' runs: a row each, a mean.
dirs=()
for c in "${singles[@]}"; do dirs+=("$out/$c"); done
if [ ${#dirs[@]} -gt 0 ]; then
  table=$(bash scripts/rounding_table.sh "${dirs[@]}" 2> /dev/null)
  nrows=$(printf '%s\n' "$table" | grep -c "^| $out/")
  [ "$nrows" -eq ${#dirs[@]} ] && printf '%s\n' "$table" | grep -q "mean [0-9.]* mm" &&
    ok "rounding table: $nrows runs and their mean depth" || bad "rounding table: $nrows rows of ${#dirs[@]}"
fi

# The report: every section, the figures it links, and ours filled in the depth rows.
if [ -s "$report" ]; then
  for h in "Penetration depth" "Main-crack surface area" "Table 4" "R = 0.9" "impacted face" \
           "Mesh convergence" "ensembles' samples" "The fibres" "numerical parameters" "Figures"; do
    grep -q "^## .*$h" "$report" && ok "report: section '$h'" || bad "report: section '$h'"
  done
  dir=$(dirname "$report")
  nfig=0
  for f in $(sed -n 's/^!\[.*\](\(.*\))$/\1/p' "$report"); do
    png "$dir/$f" && nfig=$((nfig + 1)) || bad "report: figure $f"
  done
  gt "$nfig" 9 && ok "report: $nfig figures linked and made" || bad "report: $nfig figures"
  grep -q "(not made" "$report" && bad "report: a figure not made" || ok "report: no figure missing"
  # In the depth table, the 5th column (ours) is a number in every row.
  rows=$(awk '/^## Penetration depth/{t=1; next} t && /^#/{t=0} t && /^\| `/' "$report")
  n=$(printf '%s\n' "$rows" | grep -c '^|')
  filled=$(printf '%s\n' "$rows" | awk -F'|' '$6 ~ /[0-9]/' | wc -l)
  [ "$n" -gt 0 ] && [ "$n" -eq "$filled" ] && ok "report: ours filled in all $n depth rows" || bad "report: depth rows $filled of $n"
else
  bad "report: $report missing"
fi

echo "smoke_check: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
