/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: compute ice/timestep, the critical time step of the
   ice/beam bonded lattice, as in the LAMMPS adapter
   (docs/compute_ice_timestep.md): a global scalar, collective.

     compute ID group ice/timestep
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_COMPUTE_ICE_TIMESTEP_H
#define ICEDEM_LIGGGHTS_COMPUTE_ICE_TIMESTEP_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceTimestep : public Compute {
 public:
  ComputeIceTimestep(class LAMMPS *, int &iarg, int narg, char **arg);    // LIGGGHTS's compute signature
  void init();
  double compute_scalar();

 private:
  class BondIceBeam *bond = nullptr;
};

}    // namespace LAMMPS_NS

#endif
