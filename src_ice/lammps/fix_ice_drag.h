/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ice/drag, quadratic water (and air) drag on partly
   submerged particles with a linearly implicit, unconditionally stable
   update.

     fix ID group ice/drag rho_w Cd level [current ux uy uz]
         [air rho_a Cd_a wx wy wz] [skin Ch] [rotational Cr] [axis y|z]
         [shape sphere | shape column H rho_i]

   docs/fix_ice_drag.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_DRAG_H
#define ICEDEM_FIX_ICE_DRAG_H

#include "fix_ice_water.h"

#include <string>

namespace LAMMPS_NS {

class FixIceVelocities;

class FixIceDrag : public FixIceWater {
 public:
  FixIceDrag(class LAMMPS *, int, char **);
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;

 private:
  struct Params {
    double rho, cd, level, u[3];
    double rho_a, cd_a, wind[3];
    double ch, cr;
    double height, rho_ice;    // shape column
  };
  Params evaluate() const;
  template <bool COLUMN, bool AIR, bool SKIN, bool ROT> void apply_terms(bool setup);
  using ApplyFn = void (FixIceDrag::*)(bool);
  ApplyFn apply = nullptr;
  void check_shape_matches_buoyancy();

  IceParam cd, current[3];
  IceParam rho_air, cd_air, wind[3], skin_ch, rot_cr;
  bool air = false, skin = false, rotational = false;
  FixIceVelocities *velocities = nullptr;    // the velocities of the last evaluation (setup)
  class FixIceEnergy *ledger = nullptr;      // compute ice/energy's ledger, or none (found at init)
  double total[3] = {0.0, 0.0, 0.0};
  double total_all[3] = {0.0, 0.0, 0.0};
  bool reduced = false;
};

}    // namespace LAMMPS_NS

#endif
