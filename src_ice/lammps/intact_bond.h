/* ----------------------------------------------------------------------
   IceDEM: the test behind the bonded-pair rule (docs/design.md), shared by
   the pair styles' contact loop and fix ice/guard
------------------------------------------------------------------------- */

#ifndef ICEDEM_INTACT_BOND_H
#define ICEDEM_INTACT_BOND_H

#include "lmptype.h"

namespace LAMMPS_NS {

// Whether atom i's own bond list holds an intact bond (type > 0) to the atom tagged tj; with
// newton_bond off each of the two atoms lists the bond, with it on only one of them does.
inline bool lists_intact_bond(int i, tagint tj, const int *num_bond, int *const *bond_type,
                              tagint *const *bond_atom)
{
  for (int m = 0; m < num_bond[i]; m++)
    if (bond_atom[i][m] == tj && bond_type[i][m] > 0) return true;
  return false;
}

}    // namespace LAMMPS_NS

#endif
