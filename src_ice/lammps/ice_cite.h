/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: the papers each style implements, for LAMMPS's log.cite
   (lmp->citeme). A style adds its entry in its constructor; LAMMPS prints
   each entry once per run, and not at all with -nocite.
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_CITE_H
#define ICEDEM_ICE_CITE_H

namespace LAMMPS_NS {

class LAMMPS;

namespace IceCite {
enum Work { BEAM, BLOCK_CONTACT, FLOE_CONTACT, WATER };
void add(LAMMPS *lmp, Work work);
}    // namespace IceCite

}    // namespace LAMMPS_NS

#endif
