/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ice/buoyancy, Archimedes' force on the submerged part of
   each finite-size particle (sphere cap in 3D, disc segment in 2D, or a
   vertical column standing for a piece of plate).

     fix ID group ice/buoyancy rho_w level [g value] [axis y|z]
         [shape sphere | shape column H rho_i] [dtcheck yes|no]

   docs/fix_ice_buoyancy.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_BUOYANCY_H
#define ICEDEM_FIX_ICE_BUOYANCY_H

#include "fix_ice_water.h"

namespace LAMMPS_NS {

class FixIceBuoyancy : public FixIceWater {
 public:
  FixIceBuoyancy(class LAMMPS *, int, char **);
  ~FixIceBuoyancy() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  double memory_usage() override;
  // the smallest heave limit 2/omega over the group (collective; after init)
  double critical_heave_step();

 private:
  static constexpr int NSUM = 4;    // energy, buoyant force, submerged measure, wet particles
  static constexpr double DEFAULT_G = 9.81;    // m/s^2, with neither keyword g nor fix gravity

  void check_disc_masses(double rho_water);
  void check_heave_step();
  void resolve_gravity();
  double current_g() const;
  template <bool COLUMN> void apply_force();
  using ApplyFn = void (FixIceBuoyancy::*)();
  ApplyFn apply = nullptr;

  IceParam gravity;    // keyword g, if given
  const double *gvec = nullptr;      // fix gravity's acceleration vector, if any (at setup)
  bool warned_default_g = false;
  double sums[NSUM] = {0.0, 0.0, 0.0, 0.0};
  double sums_all[NSUM] = {0.0, 0.0, 0.0, 0.0};
  bool reduced = false;
  bool masses_checked = false;
  int dtcheck = 1;              // stop a run whose step exceeds the heave limit
  double dt_checked = 0.0;      // the time step the last heave check passed (0: check at the next step)
  double *fraction = nullptr;    // per-atom submerged fraction (output)
};

}    // namespace LAMMPS_NS

#endif
