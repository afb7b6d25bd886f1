/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: fix ICE/VELOCITIES, the per-atom record of the
   velocities that the last force evaluation saw (internal, ID
   ICE_VELOCITIES, created by the first style that needs it through use()).
   The same record as the LAMMPS adapter's: velocity Verlet evaluates the
   forces of step n with v(n-1/2), but a run ends (and a restart file is
   written) with v(n); the setup of the next run must see v(n-1/2) again
   for a velocity-dependent force, or the continued run departs from the
   uninterrupted one. Saved before the evaluation of a run's last step and
   of every step that writes a restart file, the only evaluations a setup
   repeats. Per atom: v and omega at the last such evaluation, that
   step + 1 (0 = never), and v, omega and the time step at the end of that
   run or when the restart file was written.
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_VELOCITIES_H
#define ICEDEM_LIGGGHTS_FIX_ICE_VELOCITIES_H

#include "fix_ice_store.h"

namespace LAMMPS_NS {

class FixIceVelocities : public FixIceStore {
 public:
  static constexpr const char *ID = "ICE_VELOCITIES";
  static constexpr const char *STYLE = "ICE/VELOCITIES";

  // the one instance, created on first use; 'user' names the calling style in errors
  static FixIceVelocities *use(class LAMMPS *lmp, const char *user);

  FixIceVelocities(class LAMMPS *, int, char **);
  ~FixIceVelocities();
  int setmask();
  void setup_pre_force(int);
  void pre_force(int);
  void post_run();
  int pack_restart(int, double *);
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  double memory_usage();

  // At the setup of a run: velocities to evaluate with, for owned and ghost atoms (pair styles).
  // Returns false outside a setup, where the caller uses atom->v and atom->omega.
  bool setup_velocities(double **&v, double **&omega) const;

  // owned atom i: its velocity (3) and spin (3) at the evaluation this setup repeats, or nullptr
  // when the setup starts afresh for it (a new run, or its velocities changed)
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
