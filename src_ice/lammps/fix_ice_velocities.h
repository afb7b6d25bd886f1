/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ICE/VELOCITIES, the one per-atom record of the velocities
   that the last force evaluation saw. Internal (ID ICE_VELOCITIES): created
   by the first style that needs it (bond_style ice/beam with damping, pair
   styles ice/contact and ice/floe, fix ice/drag) through use().

   Velocity Verlet evaluates the forces of step n with the half-step
   velocities v(n-1/2), but a run ends (and a restart file is written) with
   the full-step v(n). The setup of the next run evaluates the forces of
   step n again; a velocity-dependent force (a dashpot, a drag) must then see
   v(n-1/2) once more, or the continued run departs from the uninterrupted
   one. This fix saves v and omega before the force evaluation of a run's
   last step and of every step that writes a restart file (no other
   evaluation is ever repeated), and at the setup of a run hands out, per
   atom, the saved values where they belong to the current state: saved at
   this step, with this time step, and with the atom's velocities unchanged
   since the end of that run (so a 'velocity' or 'set' command in between is
   honoured). Otherwise the current values.

   Per atom (FixIceStore layout, migrates and goes into restart files):
   v and omega at the last evaluation, that step + 1 (0 = never), and v,
   omega and the time step at the end of that run or when the restart file
   was written.
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_VELOCITIES_H
#define ICEDEM_FIX_ICE_VELOCITIES_H

#include "fix_ice_store.h"

namespace LAMMPS_NS {

class FixIceVelocities : public FixIceStore {
 public:
  static constexpr const char *ID = "ICE_VELOCITIES";

  // the one instance, created on first use; 'user' names the calling style in errors
  static FixIceVelocities *use(class LAMMPS *lmp, const char *user);

  FixIceVelocities(class LAMMPS *, int, char **);
  ~FixIceVelocities() override;
  int setmask() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void post_run() override;
  int pack_restart(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // At the setup of a run (between the setup's first force evaluation and the first step):
  // velocities to evaluate with, for owned and ghost atoms. Returns false outside a setup,
  // where the caller uses atom->v and atom->omega.
  bool setup_velocities(double **&v, double **&omega) const;
  // owned atom i: its velocity (3) and spin (3) at the evaluation this setup repeats, or
  // nullptr when the setup starts afresh for it (a new run, or its velocities changed)
  const double *resumed(int i) const;

 private:
  enum Column { V = 0, W = 3, STAMP = 6, V_END = 7, W_END = 10, DT_END = 13, WIDTH = 14 };
  double **vset = nullptr, **wset = nullptr;    // setup velocities, owned + ghost atoms
  int nmax_set = 0;
  bool prepared = false;
  void save_end_state(int i, double *row) const;
};

}    // namespace LAMMPS_NS

#endif
