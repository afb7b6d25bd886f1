/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: bond_style ice/beam, a breakable co-rotational elastic beam
   between two bpm/sphere particles (axial, shear, bending, torsion).

   bond_style ice/beam [break yes|no] [timoshenko yes|no] [dtcheck yes|no]
                       [simd yes|no] [inertia sphere|disc] [up ux uy uz]
   bond_coeff T E nu sigma_t tau_s zeta [section circle R | section rect W H]

   See docs/bond_ice_beam.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_BOND_ICE_BEAM_H
#define ICEDEM_BOND_ICE_BEAM_H

#include "bond.h"
#include "ice_beam_breaks.h"
#include "ice_beam_slot.h"
#include "ice_beam_slot_state.h"

#include <vector>

namespace LAMMPS_NS {

class BondIceBeam : public Bond, public IceBreakSource, public IceBeamSlot {
 public:
  // the slot layout (R0, D1, ..., NV) is IceBeamSlot's (ice_beam_slot.h)
  BondIceBeam(class LAMMPS *);
  ~BondIceBeam() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  double memory_usage() override;

  // services for the IceDEM computes
  double critical_timestep();                     // smallest 2/omega over the bonded lattice (collective)
  int local_state(int n, double *out);            // bondlist entry n -> ratio, N, M, V, T (0 if not counted)
  static constexpr int NLOCAL_OUT = 7;            // tag1 tag2 ratio N M V T
  int nbroken_local() override;                   // broken bonds owned by this rank, counted once

 protected:
  // per bond type
  double *E = nullptr, *nu = nullptr, *sigma_t = nullptr, *tau_s = nullptr, *zeta = nullptr;
  int *section_kind = nullptr;    // IceBeamSlot::SectionKind per bond type
  // moment of inertia the bond assumes for damping and the critical step (keyword inertia)
  enum InertiaKind { INERTIA_DEFAULT = -1, INERTIA_SPHERE = 0, INERTIA_DISC = 1 };
  double *sec_a = nullptr, *sec_b = nullptr;
  double *inv_sigma_t = nullptr, *inv_tau_s = nullptr;    // set at init

  // settings
  int break_flag = 1, timoshenko_flag = 0, dtcheck_flag = 1, inertia_kind = INERTIA_DEFAULT, simd_flag = 1;
  double up[3] = {0.0, 0.0, 1.0};

  // chosen at init
  int dim3 = 1, damp_flag = 0, iso_all = 1, last_choice = -1;
  double inertia_factor = 0.4;
  double dt_inertia_factor = 0.4;    // for the critical step: inertia_factor, or 2/5 when not given
  bool need_check = true;
  double dt_checked = 0.0;    // the time step the last check passed (0: check at the next evaluation)
  bool refresh_constants = true;    // recompute per-bond constants at the first mapping of a run

  class FixIceStore *store = nullptr;
  class FixIceVelocities *velocities = nullptr;    // with damping: the velocities of the last evaluation
  class FixIceEnergy *ledger = nullptr;            // compute ice/energy's ledger, or none (found at init)
  double **vel = nullptr, **omg = nullptr;          // velocities the dashpots see this evaluation
  std::vector<IceBreakListener *> breaks;   // every fix ice/beam/breaks, told of each break

  IceBeamSlotState<tagint> slots;    // bond-list entry -> slot, the per-bond state (ice_beam_slot_state.h)
  double **rotm = nullptr;    // per-atom rotation matrices (3D) of the atoms of intact bonds, every step
  std::vector<unsigned char> rot_done;    // this step's matrix of that atom is in rotm
  int maxrot = 0;

  void allocate();
  void check_orientation_integration();
  void check_time_step();
  IceBeamBonds<tagint> bonds() const;    // the slot state's view of atom, neighbor and the store
  void map_slots();                       // (re)map the slots if the bond list changed
  void break_bond(int n, double ratio);
  template <int DIM3, int BREAK, int DAMP, int EVFLAG> void eval(int eflag);
  template <int DIM3, int BREAK, int DAMP, int EVFLAG> void eval_avx2(int eflag);
  template <int DIM3, int BREAK, int DAMP, int EVFLAG> void eval_body(int eflag);
  double **frame_matrices();    // 3D: the rotation matrix of every atom of an intact bond, once per step (rotm)
  template <int DIM3, int BREAK> void book_break_energy(const double *s, int a, int b, double **orient, bool iso);
  void select_kernel();
  void (BondIceBeam::*kernel[2])(int) = {nullptr, nullptr};    // [evflag]: the loop chosen at init
};

}    // namespace LAMMPS_NS

#endif
