/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: bond_style ice/beam, the breakable co-rotational
   beam of the LAMMPS adapter (docs/bond_ice_beam.md) between particles
   whose orientation fix ice/orient carries. Each bond is evaluated by the
   LAMMPS adapter's kernel (lammps/bond_ice_beam_kernel.h) on the same slot
   state (lammps/ice_beam_slot.h), through the core beam laws. LIGGGHTS has
   no bond registry: the launcher interposes Force::new_bond (ice_liggghts.cpp).

   bond_style ice/beam [break yes|no] [timoshenko yes|no] [dtcheck yes|no]
                       [simd no] [inertia sphere|disc] [up ux uy uz]
   bond_coeff T E nu sigma_t tau_s zeta [section circle R | section rect W H]

   docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_BOND_ICE_BEAM_H
#define ICEDEM_LIGGGHTS_BOND_ICE_BEAM_H

#include "bond.h"
#include "lammps/ice_beam_breaks.h"
#include "lammps/ice_beam_slot.h"
#include "lammps/ice_beam_slot_state.h"

#include <vector>

namespace LAMMPS_NS {

class BondIceBeam : public Bond, public IceBreakSource, public IceBeamSlot {
 public:
  BondIceBeam(class LAMMPS *);
  ~BondIceBeam();
  void compute(int, int);
  void settings(int, char **);
  void coeff(int, char **);
  void init_style();
  double equilibrium_distance(int);
  void write_restart(FILE *);
  void read_restart(FILE *);
  void write_data(FILE *);
  double single(int, double, int, int, double &);

  // services for the IceDEM computes and fix ice/beam/breaks, as in the LAMMPS adapter
  double critical_timestep();            // smallest 2/omega over the bonded lattice (collective)
  int local_state(int n, double *out);   // bondlist entry n -> tag1 tag2 ratio N M V T (0: not counted)
  static constexpr int NLOCAL_OUT = 7;
  static constexpr const char *STYLE = "Bond style ice/beam";
  static constexpr double NO_BONDS_DT = 1.0e300;    // critical step reported when no bond is intact
  int nbroken_local();                   // broken bonds owned by this rank, counted once

 private:
  enum InertiaKind { INERTIA_DEFAULT = -1, INERTIA_SPHERE = 0, INERTIA_DISC = 1 };
  double *E = nullptr, *nu = nullptr, *sigma_t = nullptr, *tau_s = nullptr, *zeta = nullptr;
  double *sec_a = nullptr, *sec_b = nullptr;
  int *section_kind = nullptr;
  int break_flag = 1, timoshenko_flag = 0, dtcheck_flag = 1, inertia_kind = INERTIA_DEFAULT;
  double up[3] = {0.0, 0.0, 1.0};

  int dim3 = 1, damp_flag = 0;
  double inertia_factor = 0.4, dt_inertia_factor = 0.4;
  double dt_checked = 0.0;
  bool refresh_constants = true;

  class FixIceStore *store = nullptr;
  class FixIceOrient *orient = nullptr;
  class FixIceVelocities *velocities = nullptr;
  std::vector<IceBreakListener *> breaks;    // every fix ice/beam/breaks, told of each break
  IceBeamSlotState<int> slots;    // bond-list entry -> slot, the per-bond state (lammps/ice_beam_slot_state.h)
  double **rotm = nullptr;
  int maxrot = 0;

  void allocate();
  void check_orientation_integration();
  void check_time_step();
  void check_ghost_cutoff();
  void use_partial_bond_list();
  IceBeamBonds<int> bonds() const;    // the slot state's view of atom, neighbor and the store
  void map_slots();                    // (re)map the slots if the bond list changed
  void break_bond(int n, double ratio);
  void tally(int i, int j, int nlocal, double ebond, const double *fi, const double *del);
  template <int DIM3, int BREAK, int DAMP> void eval(double **v, double **omega);
};

}    // namespace LAMMPS_NS

#endif
