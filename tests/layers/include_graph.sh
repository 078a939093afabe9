#!/bin/sh
# The layers of DESIGN.md, checked on the include lines themselves: workbench/ includes no method
# and not the app, lattice/ includes no deal.II and not the continuum, continuum/ not the lattice,
# neither method the coupling (which sits on both), and nothing below the app includes it.
# Prints every offending line and fails when there is one.
root=${1:?usage: include_graph.sh SOURCE_DIR}
status=0
check() { # folder, pattern, what is forbidden
  hits=$(grep -rnE "^#include [<\"]($2)" "$root/$1" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "$1/ must not include $3:"
    echo "$hits"
    status=1
  fi
}
check workbench 'lattice/|continuum/|coupling/|app/' 'a method, the coupling or the app'
check lattice 'deal\.II/|continuum/|coupling/|app/' 'deal.II, the continuum, the coupling or the app'
check continuum 'lattice/|coupling/|app/' 'the lattice, the coupling or the app'
check coupling 'app/' 'the app'
[ $status -eq 0 ] && echo "include graph: workbench <- lattice, continuum <- coupling <- app (no other arrow)"
exit $status
