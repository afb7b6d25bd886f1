/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: pair_style ice/contact, contact between ice blocks.

   pair_style ice/contact [keyword value ...]
     keywords: maxpartner N, rolling mu_r, dtcheck yes|no, thickness t (2D), core f
   pair_coeff I J E nu mu sigma_p zeta

   Linear spring-dashpot normal force (k_n = E R*), plastic pressure limit
   sigma_p over the contact area (Hopkins), Coulomb friction with a
   Cundall-Strack history spring: the core law block_contact.
   See docs/pair_ice_contact.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_PAIR_ICE_CONTACT_H
#define ICEDEM_PAIR_ICE_CONTACT_H

#include "pair_ice_base.h"

#include "core/block_contact.h"

namespace LAMMPS_NS {

class PairIceContact : public PairIceBase {
 public:
  PairIceContact(class LAMMPS *);
  ~PairIceContact() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void init_style() override;
  double single(int, int, int, int, double, double, double, double &) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

  // history layout of one contact (after the partner tag)
  enum { H_XI0 = 0, H_XI1, H_XI2, H_DELTA_P, H_PLASTIC, H_SLIDING, H_NHIST };

 protected:
  double mu_roll = 0.0;
  double thickness2d = 1.0;  // depth of a 2D contact (m): a vertical section is per metre of depth
  double core = 0.0;         // crushable overlap as a fraction of the smaller diameter; 0 = none
  icedem::BlockCoeff **laws = nullptr;    // per type pair, the core law's coefficients

  typedef void (PairIceContact::*EvalFn)();
  EvalFn evalfn = nullptr;
  template <int FRICTION, int PLASTIC, int ROLLING, int CORE, int BONDS> void eval();

  void allocate() override;
  void set_law(int, int) override;
  double stiffness_bound(int, int) override;
  void fill_overlap_bound() override;
};

}    // namespace LAMMPS_NS

#endif
