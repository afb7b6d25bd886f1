/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: compute ice/energy, the energy the IceDEM styles dissipated since
   the compute was defined, by mechanism.

   compute ID all ice/energy

   Global vector of 8, cumulative: contact normal damping, contact
   tangential (slip, dashpot, rolling, springs of ended contacts), contact
   plastic work, floe slip-surface work, bond damping, energy of broken
   bonds, drag work (dissipated > 0), total. The ledger is the internal fix
   ICE_ENERGY (fix_ice_energy.h). See docs/compute_ice_energy.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_COMPUTE_ICE_ENERGY_H
#define ICEDEM_COMPUTE_ICE_ENERGY_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceEnergy : public Compute {
 public:
  static constexpr int NVALUES = 8;
  ComputeIceEnergy(class LAMMPS *, int, char **);
  ~ComputeIceEnergy() override;
  void init() override;
  void compute_vector() override;

 private:
  class FixIceEnergy *ledger = nullptr;
};

}    // namespace LAMMPS_NS

#endif
