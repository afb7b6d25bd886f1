/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: pair_style ice/floe, the floe-scale ridging contact
   (Damsgaard, Sergienko & Adcroft 2021).

   pair_style ice/floe rho_w V rho_i V g V [ridging yes|no] [heal tau]
                       [maxpartner N] [dtcheck yes|no]
   pair_coeff I J E nu mu K_Ic zeta

   2D plan-view discs of thickness d_thickness (fix property/atom). Elastic
   with Coulomb friction until ||f_n + f_t|| >= K_Ic min(h_i,h_j)^(3/2), then
   a slip surface loaded by the hydrostatic stress over the overlap area.
   See docs/pair_ice_floe.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_PAIR_ICE_FLOE_H
#define ICEDEM_PAIR_ICE_FLOE_H

#include "pair_ice_base.h"

namespace LAMMPS_NS {

class PairIceFloe : public PairIceBase {
 public:
  PairIceFloe(class LAMMPS *);
  ~PairIceFloe() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void init_style() override;
  double single(int, int, int, int, double, double, double, double &) override;

  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // history layout of one floe contact (after the partner tag)
  enum { F_XI0 = 0, F_XI1, F_XI2, F_DELTA_P, F_FAILED, F_SLIDING, F_AREA, F_TFAIL, F_NHIST };

 protected:
  double rho_w = -1.0, rho_i = -1.0, gravity = -1.0;
  int ridging = 0;
  double heal_tau = 0.0;

  int thickness_index = -1;
  double *thickness = nullptr;  // atom->dvector[thickness_index], refreshed each step
  int comm_each_step = 0;       // forward-communicate thickness (and radius when ridging)
  double *maxthick = nullptr;
  double *ridge_area = nullptr; // plan area each owned atom loses to ridging this step
  int nmax_ridge = 0;

  typedef void (PairIceFloe::*FloeEvalFn)();
  FloeEvalFn floe_evalfn = nullptr;
  template <int FRICTION, int RIDGE, int HEAL, int BONDS> void eval_floe();

  double stiffness_bound(int, int) override;
  void fill_overlap_bound() override;
  void check_ridging_integrator();
};

}    // namespace LAMMPS_NS

#endif
