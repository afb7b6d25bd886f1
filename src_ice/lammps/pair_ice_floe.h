/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: pair_style ice/floe, the floe-scale ridging contact
   (Damsgaard, Sergienko & Adcroft 2021).

   pair_style ice/floe rho_w V rho_i V g V [ridging yes|no] [soften yes|no]
                       [exponent n] [width W] [heal tau] [maxpartner N]
                       [dtcheck yes|no]
   pair_coeff I J E nu mu K_Ic zeta          (K_Ic = 0: the pair never fails)

   2D plan-view discs of thickness d_thickness (fix property/atom). Elastic
   with Coulomb friction until ||f_n + f_t|| >= K_Ic W min(h_i,h_j)^n, then
   a slip surface loaded by the hydrostatic stress over the overlap area
   (soften no: plastic at the failure force).
   See docs/pair_ice_floe.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_PAIR_ICE_FLOE_H
#define ICEDEM_PAIR_ICE_FLOE_H

#include "pair_ice_base.h"

namespace icedem {
struct FloeCoeff;
}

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
  int soften = 1;          // failed contacts weaken to the slip surface (0: plastic at F_c)
  double fail_exp = 1.5;   // F_c = K_Ic width h_min^fail_exp
  double width = 1.0;      // contact width (m) K_Ic is per metre of; 1: whole-contact K_Ic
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
  icedem::FloeCoeff law_of(const Coeff &c) const;    // the core law's coefficients of a type pair

  double stiffness_bound(int, int) override;
  void fill_overlap_bound() override;
  void check_ridging_integrator();
};

}    // namespace LAMMPS_NS

#endif
