/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: compute ice/timestep, the critical time step of the ice/beam
   bonded lattice, or with keyword 'all' of every IceDEM style in use.

   compute ID group ice/timestep [all]

   Global scalar: 2/omega_max, omega_max^2 bounded by the largest sum, over
   the bonds of one atom, of each bond element's largest eigenvalue of
   M^-1 K (axial, shear/bending with rotational inertia, torsion).
   'all': the smallest of the bonds', the contact pair styles' and the
   buoyancy fixes' limits, and a global vector of the three.
   See docs/compute_ice_timestep.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_COMPUTE_ICE_TIMESTEP_H
#define ICEDEM_COMPUTE_ICE_TIMESTEP_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeIceTimestep : public Compute {
 public:
  ComputeIceTimestep(class LAMMPS *, int, char **);
  ~ComputeIceTimestep() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  bool every_style = false;    // keyword 'all'
  class BondIceBeam *bond = nullptr;
  std::vector<class PairIceBase *> pairs;
  std::vector<class FixIceBuoyancy *> floats;
};

}    // namespace LAMMPS_NS

#endif
