#!/bin/sh
# The layers of DESIGN.md, checked on the include lines themselves: workbench/ includes no method
# and not the app, lattice/ includes no deal.II and not the continuum, continuum/ not the lattice.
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
check workbench 'lattice/|continuum/|app/' 'a method or the app'
check lattice 'deal\.II/|continuum/|app/' 'deal.II, the continuum or the app'
check continuum 'lattice/|app/' 'the lattice or the app'
[ $status -eq 0 ] && echo "include graph: workbench <- lattice, continuum <- app (no other arrow)"
exit $status
