/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/buoyancy, Archimedes' force on the
   submerged part of each particle (sphere cap in 3D, disc segment in 2D,
   or a column standing for a piece of plate). The law is src_ice/core's
   (core/buoyancy.h), as in the LAMMPS adapter.

     fix ID group ice/buoyancy rho_w level [g value] [axis y|z]
         [shape sphere | shape column H rho_i] [dtcheck yes|no]

   docs/fix_ice_buoyancy.md, docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_BUOYANCY_H
#define ICEDEM_LIGGGHTS_FIX_ICE_BUOYANCY_H

#include "fix_ice_water.h"

namespace LAMMPS_NS {

class FixIceBuoyancy : public FixIceWater {
 public:
  FixIceBuoyancy(class LAMMPS *, int, char **);
  ~FixIceBuoyancy();
  int setmask();
  void init();
  void setup(int);
  void min_setup(int);
  void post_force(int);
  void min_post_force(int);
  double compute_scalar();
  double compute_vector(int);
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  double memory_usage();

 private:
  static constexpr int NSUM = 4;    // energy, buoyant force, submerged measure, wet particles
  static constexpr double DEFAULT_G = 9.81;    // m/s^2, with neither keyword g nor fix gravity

  void resolve_gravity();
  double current_g() const;
  void check_heave_step();
  void check_disc_masses(double rho_water);
  void apply_force();

  icedem_liggghts::IceParam gravity;         // keyword g, if given
  class FixGravity *gravity_fix = nullptr;    // the fix gravity g comes from, if any (at setup)
  bool warned_default_g = false;
  double sums[NSUM] = {0.0, 0.0, 0.0, 0.0};
  double sums_all[NSUM] = {0.0, 0.0, 0.0, 0.0};
  bool reduced = false;
  bool masses_checked = false;
  bool dtcheck = true;        // stop a run whose step exceeds the heave limit
  double dt_checked = 0.0;    // the time step the last heave check passed (0: check at the next step)
  double *fraction = nullptr;    // per-atom submerged fraction (output)
};

}    // namespace LAMMPS_NS

#endif
