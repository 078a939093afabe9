#!/bin/bash
# CTest: the continuum on 2 MPI ranks writes the gauges of 1 rank (to 1e-9 relative, the
# tolerance of bench/continuum_mpi_ranks --compare: both runs do the same arithmetic but may sum
# the contributions at the partition interface in another order). Scene: the headline case on a
# reduced 24 mm plate (contact, EOS and rock laws, gauges in both marble layers), 3 us.
#   mpi_ranks_agree.sh MPIEXEC BENCH_EXE CASE WORK_DIR
set -euo pipefail
mpiexec=$1 bench=$2 case=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
set_args=("geometry.parameters.diameter=24 mm" "geometry.parameters.gap=0.2 mm"
          "gauges.gauge1.radius=4 mm" "gauges.gauge2.radius=4 mm" "time.end=3 us")
for n in 1 2; do
  out=$("$mpiexec" --oversubscribe -np $n "$bench" "$case" "$work/np$n" "${set_args[@]}" 2>&1)
  echo "$out" | tail -1
  # the run really used n ranks (its last line: "<n> rank(s): ... cells, ... steps")
  echo "$out" | grep -q "^$n rank(s): " || { echo "expected a run on $n rank(s)"; exit 1; }
done
"$bench" --compare "$work/np1/gauges.csv" "$work/np2/gauges.csv"
