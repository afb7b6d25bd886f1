/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/orient, the orientation of each particle
   (a unit quaternion w i j k, identity at creation), which LIGGGHTS 3.8's
   atom styles lack (no atom->quat, no bpm/sphere) and bond_style ice/beam
   needs. Each step it turns the quaternion by the particle's angular
   velocity, after the time integrator (fix nve/sphere) has updated omega
   by half a step, as LAMMPS's fix nve/bpm/sphere does (core/orientation.h),
   and sends it to the ghosts before the forces. It travels with its atom
   and goes into restart files; f_ID[1..4] dumps it.

     fix ID group ice/orient

   docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_ORIENT_H
#define ICEDEM_LIGGGHTS_FIX_ICE_ORIENT_H

#include "fix_ice_store.h"

namespace LAMMPS_NS {

class FixIceOrient : public FixIceStore {
 public:
  static constexpr const char *STYLE = "ice/orient";
  FixIceOrient(class LAMMPS *, int, char **);
  int setmask();
  void init();
  void initial_integrate(int);
  void setup_pre_force(int);
  void pre_force(int);
  void set_arrays(int);
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);

  double **quat() const { return values; }    // owned and ghost atoms, current after pre_force

 private:
  double half_dt = 0.0;
};

}    // namespace LAMMPS_NS

#endif
