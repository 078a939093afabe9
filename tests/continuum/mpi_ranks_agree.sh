#!/bin/bash
# CTest: `mpirun -np 2 shockbench run ... --method continuum` writes the gauges of one process,
# to 1e-9 relative (the tolerance of bench/continuum_mpi_ranks --compare: both runs do the same
# arithmetic but may sum the contributions at the partition interface in another order). Scene:
# the headline case on a reduced 24 mm plate (contact, EOS and rock laws, gauges in both marble
# layers), 3 us.
#   mpi_ranks_agree.sh MPIEXEC SHOCKBENCH BENCH_EXE CASE WORK_DIR
set -euo pipefail
mpiexec=$1 shockbench=$2 bench=$3 case=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
set_args=(--set "geometry.parameters.diameter=24 mm" --set "geometry.parameters.gap=0.2 mm"
          --set "gauges.gauge1.radius=4 mm" --set "gauges.gauge2.radius=4 mm"
          --set "time.end=3 us")
"$shockbench" run "$case" --method continuum --quiet --out "$work/np1" "${set_args[@]}" > /dev/null
"$mpiexec" --oversubscribe -np 2 "$shockbench" run "$case" --method continuum --quiet \
  --out "$work/np2" "${set_args[@]}" > /dev/null
# the second run really used 2 ranks
grep -q '"mpi_ranks": 2' "$work/np2/summary.json" || { echo "np2 did not run on 2 ranks"; exit 1; }
grep -q '"mpi_ranks": 1' "$work/np1/summary.json" || { echo "np1 did not run on 1 rank"; exit 1; }
"$bench" --compare "$work/np1/continuum/gauges.csv" "$work/np2/continuum/gauges.csv"
# the lattice runs on one process: asked for under mpirun it is one clear error, not a race
if "$mpiexec" --oversubscribe -np 2 "$shockbench" run "$case" --method lattice --quiet \
     --out "$work/lattice" "${set_args[@]}" > "$work/lattice.log" 2>&1; then
  echo "the lattice ran under mpirun -np 2"; exit 1
fi
grep -q "started as 2 MPI processes" "$work/lattice.log" || { cat "$work/lattice.log"; exit 1; }
echo "ok"
