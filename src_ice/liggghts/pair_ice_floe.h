/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: pair_style ice/floe, the floe-scale contact of
   Damsgaard, Sergienko & Adcroft (2021) in plan view (2D discs of a
   per-atom thickness): elastic with Coulomb friction until
   ||f_n + f_t|| >= K_Ic min(h_i,h_j)^(3/2), then a slip surface loaded by
   the hydrostatic stress over the overlap area, healing over tau. The law
   is core/floe_contact.h, as in the LAMMPS adapter.

     pair_style ice/floe rho_w V rho_i V g V [heal tau] [maxpartner N] [dtcheck yes|no]
     pair_coeff I J E nu mu K_Ic zeta
     fix ID all property/atom thickness scalar yes yes no H     (the floe thickness)

   Ridging (keyword ridging yes) is refused: the radius changes it makes,
   and their communication to the ghosts, are not ported yet (docs/liggghts.md).
   docs/pair_ice_floe.md, docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_PAIR_ICE_FLOE_H
#define ICEDEM_LIGGGHTS_PAIR_ICE_FLOE_H

#include "pair_ice_base.h"

#include "core/floe_contact.h"

#include <utility>

namespace LAMMPS_NS {

class PairIceFloe : public PairIceBase {
 public:
  PairIceFloe(class LAMMPS *);
  ~PairIceFloe();
  void compute(int, int);
  void settings(int, char **);
  void init_style();
  void write_restart_settings(FILE *);
  void read_restart_settings(FILE *, const int, const int);
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);

  // history layout of one floe contact (after the partner tag), as in the LAMMPS adapter
  enum { F_XI0 = 0, F_XI1, F_XI2, F_DELTA_P, F_FAILED, F_SLIDING, F_AREA, F_TFAIL, F_NHIST };

 private:
  double rho_w = -1.0, rho_i = -1.0, gravity = -1.0;
  double heal_tau = 0.0;
  class Fix *thickness_fix = nullptr;    // fix property/atom thickness
  double *thickness = nullptr;           // its per-atom values, refreshed each step
  double *maxthick = nullptr;
  icedem::FloeCoeff **laws = nullptr;

  void allocate();
  void set_law(int, int);
  double stiffness_bound(int, int);
  template <bool FRICTION, bool HEAL> void eval();
  using EvalFn = void (PairIceFloe::*)();
  EvalFn evalfn = nullptr;
};

}    // namespace LAMMPS_NS

#endif
