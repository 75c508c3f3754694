#!/usr/bin/env bash
# Repeatable instruction counts per call of the kernels that
# constitutive-benchmarks times: valgrind --tool=callgrind counts only inside
# run_kernel() of kernel-loop, which calls the kernel a fixed number of times
# (the set-up of the inputs, about 1024 matrices, is included and amortised).
# Usage: benchmarks/instruction_counts.sh [BUILD_DIR]
set -euo pipefail
build="${1:-$(dirname "$0")/../build}"
exe="$build/benchmarks/kernel-loop"
calls=20000
count() {
  local label="$1"; shift
  valgrind --tool=callgrind --callgrind-out-file=/tmp/instruction_counts.out \
    --collect-atstart=no --toggle-collect='*run_kernel*' \
    "$exe" "$@" "$calls" >/dev/null 2>&1
  local instructions
  instructions=$(callgrind_annotate /tmp/instruction_counts.out 2>/dev/null |
                 awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  printf '%-50s %6d instructions per call\n' "$label" $((instructions / calls))
}
count "SVD 2x2, signed_svd" signed_svd 2 -
count "SVD 2x2, Eigen JacobiSVD" eigen_svd 2 -
count "SVD 3x3, signed_svd" signed_svd 3 -
count "SVD 3x3, Eigen JacobiSVD" eigen_svd 3 -
for dim in 2 3; do
  for model in corotated fixed_corotated neo_hookean neo_hookean_isochoric stvk; do
    count "${dim}D $model, psi+P+projected dP/dF" material $dim $model
  done
  for extension in none c1 c2; do
    count "${dim}D neo_hookean $extension, psi+P+exact dP/dF" exact $dim neo_hookean:$extension
  done
  count "${dim}D invariant Neo-Hookean baseline" invariant $dim -
done
