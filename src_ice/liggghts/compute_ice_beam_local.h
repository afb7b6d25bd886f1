/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: compute ice/beam/local, one row per intact ice/beam
   bond with both atoms in the group, as in the LAMMPS adapter
   (docs/compute_ice_beam_local.md): tag1 tag2 ratio N M V T.

     compute ID group ice/beam/local
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_COMPUTE_ICE_BEAM_LOCAL_H
#define ICEDEM_LIGGGHTS_COMPUTE_ICE_BEAM_LOCAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceBeamLocal : public Compute {
 public:
  ComputeIceBeamLocal(class LAMMPS *, int &iarg, int narg, char **arg);    // LIGGGHTS's compute signature
  ~ComputeIceBeamLocal();
  void init();
  void compute_local();
  double memory_usage();

 private:
  class BondIceBeam *bond = nullptr;
  double **rows = nullptr;
  int maxrows = 0;
};

}    // namespace LAMMPS_NS

#endif
