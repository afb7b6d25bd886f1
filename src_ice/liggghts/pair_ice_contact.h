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

#include "pair.h"

#include "core/block_contact.h"

#include <utility>

namespace LAMMPS_NS {

class ContactHistory;
class FixIceVelocities;

class PairIceContact : public Pair {
 public:
  PairIceContact(class LAMMPS *);
  ~PairIceContact();
  void compute(int, int);
  void settings(int, char **);
  void coeff(int, char **);
  void init_style();
  double init_one(int, int);
  void write_restart(FILE *);
  void read_restart(FILE *, const int, const int);
  void write_restart_settings(FILE *);
  void read_restart_settings(FILE *, const int, const int);
  double memory_usage();

  enum { H_XI0 = 0, H_XI1, H_XI2, H_DELTA_P, H_PLASTIC, H_SLIDING, H_NHIST };

 private:
  int maxpartner = 16;
  int dtcheck = 1;
  double mu_roll = 0.0;
  double thickness2d = 1.0;    // depth of a 2D contact (m): a vertical section is per metre of depth
  double core = 0.0;           // crushable overlap as a fraction of the smaller diameter; 0 = none

  // per type pair (i <= j as given, both orders after init_one)
  double **E = nullptr, **nu = nullptr, **mu = nullptr, **sigma_p = nullptr, **zeta = nullptr;
  icedem::BlockCoeff **laws = nullptr;
  double *maxrad = nullptr, *minmass = nullptr;    // per type, over all atoms at init

  ContactHistory *history = nullptr;
  FixIceVelocities *velocities = nullptr;
  bool history_active = false;
  int features = 0;    // friction 8, plastic 4, rolling 2, core 1: the law compute() runs
  double dt_checked = 0.0;

  void allocate();
  void mix(int, int);
  void gather_type_extremes();
  void check_time_step();
  template <bool FRICTION, bool PLASTIC, bool ROLLING, bool CORE> void eval();
  using EvalFn = void (PairIceContact::*)();
  EvalFn evalfn = nullptr;
  template <int... B> static EvalFn pick(int features, std::integer_sequence<int, B...>);
};

}    // namespace LAMMPS_NS

#endif
