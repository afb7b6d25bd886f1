/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/drag, quadratic water (and air) drag on
   partly submerged particles with the linearly implicit update of the
   LAMMPS adapter. The laws are src_ice/core's (core/drag.h).

     fix ID group ice/drag rho_w Cd level [current ux uy uz]
         [air rho_a Cd_a wx wy wz] [skin Ch] [rotational Cr] [axis y|z]
         [shape sphere | shape column H rho_i]

   docs/fix_ice_drag.md, docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_DRAG_H
#define ICEDEM_LIGGGHTS_FIX_ICE_DRAG_H

#include "fix_ice_water.h"

namespace LAMMPS_NS {

class FixIceVelocities;

class FixIceDrag : public FixIceWater {
 public:
  FixIceDrag(class LAMMPS *, int, char **);
  void post_create();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  double compute_vector(int);

 private:
  struct Params {
    double rho, cd, level, u[3];
    double rho_a, cd_a, wind[3];
    double ch, cr;
    double height, rho_ice;    // shape column
  };
  Params evaluate() const;
  void apply_terms(bool setup);
  // the drag of atom i from the velocities vi (and spin wi) over a kick dt_kick
  template <bool COLUMN> void drag_one(int i, const Params &p, const double *vi, const double *wi, double dt_kick);
  void warn_forces_after();
  void check_shape_matches_buoyancy();

  icedem_liggghts::IceParam cd, current[3];
  icedem_liggghts::IceParam rho_air, cd_air, wind[3], skin_ch, rot_cr;
  bool air = false, skin = false, rotational = false;
  FixIceVelocities *velocities = nullptr;    // the velocities of the last evaluation (setup)
  double total[3] = {0.0, 0.0, 0.0};
  double total_all[3] = {0.0, 0.0, 0.0};
  bool reduced = false;
};

}    // namespace LAMMPS_NS

#endif
