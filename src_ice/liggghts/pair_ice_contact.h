/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: pair_style ice/contact, the ice-block contact law
   (core/block_contact.h: linear spring-dashpot normal force with a plastic
   cap sigma_p A, Coulomb friction on a Cundall-Strack history spring,
   rolling resistance, an optional intact core), as a plain pair style with
   its own history store (contact_history.h), as in the LAMMPS adapter.

     pair_style ice/contact [maxpartner N] [rolling mu_r] [thickness t] [core f] [dtcheck yes|no]
     pair_coeff I J E nu mu sigma_p zeta

   docs/pair_ice_contact.md, docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_PAIR_ICE_CONTACT_H
#define ICEDEM_LIGGGHTS_PAIR_ICE_CONTACT_H

#include "pair_ice_base.h"

#include "core/block_contact.h"

#include <utility>

namespace LAMMPS_NS {

class PairIceContact : public PairIceBase {
 public:
  PairIceContact(class LAMMPS *);
  ~PairIceContact();
  void compute(int, int);
  void settings(int, char **);
  void init_style();
  void write_restart_settings(FILE *);
  void read_restart_settings(FILE *, const int, const int);

  enum { H_XI0 = 0, H_XI1, H_XI2, H_DELTA_P, H_PLASTIC, H_SLIDING, H_NHIST };

 private:
  double mu_roll = 0.0;
  double thickness2d = 1.0;    // depth of a 2D contact (m): a vertical section is per metre of depth
  double core = 0.0;           // crushable overlap as a fraction of the smaller diameter; 0 = none
  icedem::BlockCoeff **laws = nullptr;    // per type pair, the core law's coefficients

  void allocate();
  void set_law(int, int);
  double stiffness_bound(int, int);
  template <bool FRICTION, bool PLASTIC, bool ROLLING, bool CORE> void eval();
  using EvalFn = void (PairIceContact::*)();
  EvalFn evalfn = nullptr;
  template <int... B> static EvalFn pick(int features, std::integer_sequence<int, B...>);
};

}    // namespace LAMMPS_NS

#endif
