#!/usr/bin/env bash
# Backward Euler, Newmark, generalized-alpha and SUNDIALS IDA on the same
# dynamic problems (results and discussion: doc/benchmarks.md, "Dynamics:
# backward Euler and IDA" and "Every scheme to rest").
#
#   benchmarks/dynamics_benchmark.sh [all|cube|bar]      # default all
#
# cube: parameter_files/scattered_recovery.prm as shipped (4^3 Q1 hexahedra,
#   375 DoFs, scattered start, C2 Neo-Hookean, Rayleigh mass damping 5/s,
#   End time 1.5 s, Linear solver cg) with backward Euler (Time step 0.02)
#   and with IDA (reporting interval 0.02, relative tolerance 1e-4, absolute
#   1e-6); IDA once more with End time = $CUBE_IDA_LONG_END (default 4 s)
#   because it is not at rest by 1.5 s; and Newmark (average acceleration),
#   generalized-alpha with rho_inf = 0.8 and 0 (Time step 0.02) and
#   backward Euler, all with End time = $CUBE_IDA_LONG_END, for the time to
#   rest of every scheme.
# bar: a box 4 x 0.5 x 0.5 m of 128 x 16 x 16 Q1 hexahedra (111843 DoFs),
#   Neo-Hookean E = 1e6 Pa, nu = 0.3, density 1000, clamped at x = 0,
#   released under gravity, End time $BAR_END_TIME (default 0.02 s), Time
#   step 0.002 (IDA: reporting interval), CG + ML AMG; backward Euler, IDA,
#   Newmark and generalized-alpha (rho_inf = 0.8) on each number of ranks
#   in $BAR_RANKS (default "1 2").
#
# Every run: /usr/bin/time -v around the program, Output/Write fields =
# false. Prints the raw figures as Markdown tables: wall time and peak RSS
# (largest process) from /usr/bin/time; steps (backward Euler: accepted
# steps, rejected attempts separately; IDA: internal steps of the final
# report); Newton and linear iterations per step (backward Euler: of the
# accepted steps, from statistics.csv; IDA: totals of the final report); the
# time to rest of the cube (first row of statistics.csv with kinetic_energy
# < 1e-6 * initial elastic energy and inverted_cells == 0: the simulated
# time, the sum of wall_seconds up to that row, and the time since launch
# at which that step was printed); the explicit time step estimate
# h / c_p. The generated parameter files, logs (log.txt, with the launch
# offset in seconds before each line in stamped.txt), time.txt and the
# results folders stay in $WORK (default: a new folder from mktemp -d).
# The executable is $BUILD_DIR/invertible-elasticity (default build/).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${BUILD_DIR:-$top/build}/invertible-elasticity"
work="${WORK:-$(mktemp -d /tmp/ie-dynamics.XXXXXX)}"
mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

mode="${1:-all}"
bar_end="${BAR_END_TIME:-0.02}"
bar_ranks="${BAR_RANKS:-1 2}"
cube_long_end="${CUBE_IDA_LONG_END:-4}"
[ -x "$exe" ] || { echo "no executable $exe (set BUILD_DIR)" >&2; exit 1; }
echo "executable: $exe"
echo "work folder: $work"
echo

# cube_prm SCHEME [END_TIME] [RHO]: the shipped file without its Scheme,
# End time and Output folder, which come in the subsections appended
# (entered again; an entry may not be set twice in one file).
# RHO: generalized-alpha's spectral radius at infinity.
cube_prm() {
  local scheme=$1 end=${2:-} rho=${3:-}
  grep -v -E '^ *set (Scheme|End time|Output folder) ' \
    "$top/parameter_files/scattered_recovery.prm"
  echo "subsection Time integration"
  echo "  set Scheme = $scheme"
  echo "  set End time = ${end:-1.5}"
  if [ -n "$rho" ]; then
    echo "  subsection Generalized alpha"
    echo "    set Spectral radius at infinity = $rho"
    echo "  end"
  fi
  echo "  subsection IDA"
  echo "    set Relative tolerance = 1e-4"
  echo "    set Absolute tolerance = 1e-6"
  echo "  end"
  echo "end"
  echo "subsection Output"
  echo "  set Output folder = results"
  echo "  set Write fields  = false"
  echo "end"
}

# bar_prm SCHEME
bar_prm() {
  cat <<EOF
# Cantilever 4 x 0.5 x 0.5 m released under gravity (dynamics_benchmark.sh).
set Dimension = 3
subsection Geometry
  set Generator    = box
  set Lower corner = 0, 0, 0
  set Upper corner = 4, 0.5, 0.5
  set Subdivisions = 128, 16, 16
end
subsection Material
  set Model           = neo_hookean
  set Young's modulus = 1e6
  set Poisson's ratio = 0.3
  set Density         = 1000
end
subsection Boundary conditions
  subsection Dirichlet 1
    set Boundary ids = 0
  end
end
subsection Loading
  set Gravity = 0, 0, -9.81
end
subsection Time integration
  set Scheme    = $1
  set End time  = $bar_end
  set Time step = 0.002
  subsection IDA
    set Relative tolerance = 1e-4
    set Absolute tolerance = 1e-6
  end
end
subsection Linear solver
  set Type = cg
end
subsection Output
  set Output folder = results
  set Write fields  = false
end
EOF
}

# run NAME RANKS < PRM: one run in $work/NAME.
run() {
  local name=$1 ranks=$2 dir="$work/$1"
  local launcher=()
  [ "$ranks" -eq 1 ] || launcher=(mpirun -np "$ranks")
  rm -rf "$dir"
  mkdir -p "$dir"
  cat > "$dir/$name.prm"
  echo "running $name ($ranks rank(s)) ..." >&2
  (
    cd "$dir"
    start=$EPOCHREALTIME
    /usr/bin/time -v -o time.txt "${launcher[@]}" "$exe" "$name.prm" 2>&1 |
      while IFS= read -r line; do
        printf '%s %s\n' "$EPOCHREALTIME" "$line"
      done |
      awk -v s="$start" '{ t = $1; sub(/^[^ ]* /, ""); printf "%.3f %s\n", t - s, $0 }' \
        > stamped.txt
  ) || echo "  $name exited with a non-zero status (see $dir/log.txt)" >&2
  cut -d' ' -f2- "$dir/stamped.txt" > "$dir/log.txt"
  # A run that fails leaves its converged steps in results.partial/.
  if [ ! -d "$dir/results" ] && [ -d "$dir/results.partial" ]; then
    ln -s results.partial "$dir/results"
  fi
}

# wall DIR: seconds from /usr/bin/time's "Elapsed (wall clock)" line.
wall() {
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0;
      for (i = 1; i <= n; ++i) s = 60 * s + p[i]; print s }' "$1/time.txt"
}
rss_mb() {
  awk -F': ' '/Maximum resident set size/ { printf "%.0f", $2 / 1024 }' "$1/time.txt"
}

# row CASE SCHEME RANKS NAME DT_CFL: one line of the main table.
row() {
  local case=$1 scheme=$2 ranks=$3 dir="$work/$4" dtcfl=$5
  local w rss dofs steps newton linear rejected tend
  w=$(wall "$dir")
  rss=$(rss_mb "$dir")
  dofs=$(awk '/^mesh:/ { print $5 }' "$dir/log.txt")
  rejected=$(grep -c "not converged" "$dir/log.txt" || true)
  tend=$(awk -F, 'END { print $2 }' "$dir/results/statistics.csv")
  if [ "$scheme" = ida ]; then
    read -r steps newton linear < <(awk '/^IDA: / { print $2, $4, $7 }' "$dir/log.txt")
  else
    read -r steps newton linear < <(awk -F, 'NR > 2 { ++s; n += $4; l += $5 }
        END { print s, n, l }' "$dir/results/statistics.csv")
  fi
  awk -v c="$case" -v sc="$scheme" -v r="$ranks" -v d="$dofs" -v te="$tend" \
      -v s="$steps" -v rj="$rejected" -v n="$newton" -v l="$linear" \
      -v w="$w" -v m="$rss" -v cfl="$dtcfl" 'BEGIN {
    printf "| %s | %s | %d | %d | %g | %d | %d | %.2f | %.1f | %.2f | %.2f | %.2f | %.4g | %.3g | %s |\n",
      c, sc, r, d, te, s, rj, s / w, w, n / s, l / s, l / n, te / s, te / s / cfl, m }'
}

header() {
  echo "| case | scheme | ranks | DoFs | simulated s | steps | rejected attempts | steps / s | wall s | Newton its / step | linear its / step | linear its / Newton it | mean dt (s) | mean dt / dt_CFL | peak RSS (MB) |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
}

# rest NAME: the first row at rest (see the top), or "not reached".
rest() {
  local dir="$work/$1"
  local line
  line=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      NR == 2 { e0 = $c["elastic_energy"] }
      { w += $c["wall_seconds"] }
      NR > 2 && $c["kinetic_energy"] < 1e-6 * e0 && $c["inverted_cells"] == 0 {
        printf "%d %s %.3f %.6g", $c["step"], $c["time"], w, 1e-6 * e0; exit }' \
      "$dir/results/statistics.csv")
  if [ -z "$line" ]; then
    echo "| $1 | not reached by t = $(awk -F, 'END { printf "%g", $2 }' "$dir/results/statistics.csv") | | | | |"
    return
  fi
  local step t w threshold launch
  read -r step t w threshold <<< "$line"
  launch=$(awk -v s="$step" '$2 == "step" && $3 == s && $4 == "t" && !/not converged/ {
      print $1; exit }' \
    "$dir/stamped.txt")
  echo "| $1 | $t | $step | $w | $launch | $threshold |"
}

# cfl E NU RHO H: "c_p dt_CFL", the dilatational wave speed
# sqrt((lambda + 2 mu) / rho) and the estimate h_min / c_p of the explicit
# stable step (h_min: the smallest edge of the Q1 hexahedra).
cfl() {
  awk -v E="$1" -v nu="$2" -v rho="$3" -v h="$4" 'BEGIN {
    lambda = E * nu / ((1 + nu) * (1 - 2 * nu)); mu = E / (2 * (1 + nu));
    cp = sqrt((lambda + 2 * mu) / rho);
    printf "%.6g %.6g\n", cp, h / cp }'
}
read -r cube_cp cube_cfl < <(cfl 1000 0.3 1 0.25)
read -r bar_cp bar_cfl < <(cfl 1e6 0.3 1000 0.03125)

if [ "$mode" = all ] || [ "$mode" = cube ]; then
  cube_prm "backward euler" | run cube_be 1
  cube_prm ida | run cube_ida 1
  cube_prm ida "$cube_long_end" | run cube_ida_long 1
  cube_prm "backward euler" "$cube_long_end" | run cube_be_long 1
  cube_prm newmark "$cube_long_end" | run cube_newmark_long 1
  cube_prm "generalized alpha" "$cube_long_end" 0.8 | run cube_galpha08_long 1
  cube_prm "generalized alpha" "$cube_long_end" 0 | run cube_galpha0_long 1
fi
if [ "$mode" = all ] || [ "$mode" = bar ]; then
  for ranks in $bar_ranks; do
    bar_prm "backward euler" | run "bar_be_np$ranks" "$ranks"
    bar_prm ida | run "bar_ida_np$ranks" "$ranks"
    bar_prm newmark | run "bar_newmark_np$ranks" "$ranks"
    bar_prm "generalized alpha" | run "bar_galpha_np$ranks" "$ranks"
  done
fi

header
if [ "$mode" = all ] || [ "$mode" = cube ]; then
  row "cube" "backward euler" 1 cube_be "$cube_cfl"
  row "cube" ida 1 cube_ida "$cube_cfl"
  row "cube, End time $cube_long_end" ida 1 cube_ida_long "$cube_cfl"
  row "cube, End time $cube_long_end" "backward euler" 1 cube_be_long "$cube_cfl"
  row "cube, End time $cube_long_end" newmark 1 cube_newmark_long "$cube_cfl"
  row "cube, End time $cube_long_end" "generalized alpha 0.8" 1 cube_galpha08_long "$cube_cfl"
  row "cube, End time $cube_long_end" "generalized alpha 0" 1 cube_galpha0_long "$cube_cfl"
fi
if [ "$mode" = all ] || [ "$mode" = bar ]; then
  for ranks in $bar_ranks; do
    row "bar" "backward euler" "$ranks" "bar_be_np$ranks" "$bar_cfl"
    row "bar" ida "$ranks" "bar_ida_np$ranks" "$bar_cfl"
    row "bar" newmark "$ranks" "bar_newmark_np$ranks" "$bar_cfl"
    row "bar" "generalized alpha 0.8" "$ranks" "bar_galpha_np$ranks" "$bar_cfl"
  done
fi

if [ "$mode" = all ] || [ "$mode" = cube ]; then
  echo
  echo "| run | t at rest (s) | row (step) | sum of wall_seconds to it (s) | printed at (s since launch) | kinetic threshold (J) |"
  echo "|---|---|---|---|---|---|"
  rest cube_be
  rest cube_ida
  rest cube_ida_long
  rest cube_be_long
  rest cube_newmark_long
  rest cube_galpha08_long
  rest cube_galpha0_long
fi

echo
echo "| case | E (Pa) | nu | rho (kg/m^3) | h_min (m) | c_p (m/s) | dt_CFL = h_min / c_p (s) |"
echo "|---|---|---|---|---|---|---|"
echo "| cube (4^3 on the unit cube, reference mesh) | 1000 | 0.3 | 1 | 0.25 | $cube_cp | $cube_cfl |"
echo "| bar (128 x 16 x 16 on 4 x 0.5 x 0.5) | 1e6 | 0.3 | 1000 | 0.03125 | $bar_cp | $bar_cfl |"

echo
echo "energy balance lines (final report):"
for dir in "$work"/*/; do
  [ -f "$dir/log.txt" ] || continue
  printf '%s: %s\n' "$(basename "$dir")" "$(grep '^energy balance' "$dir/log.txt" || echo '-')"
done
