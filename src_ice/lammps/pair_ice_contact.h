/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: pair_style ice/contact, contact between ice blocks.

   pair_style ice/contact [keyword value ...]
     keywords: maxpartner N, rolling mu_r, dtcheck yes|no, thickness t (2D)
   pair_coeff I J E nu mu sigma_p zeta

   Linear spring-dashpot normal force (k_n = E R*), plastic pressure limit
   sigma_p over the contact area (Hopkins), Coulomb friction with a
   Cundall-Strack history spring. See docs/pair_ice_contact.md.
   Also the base of pair_style ice/floe (same coefficient layout).
------------------------------------------------------------------------- */

#ifndef ICEDEM_PAIR_ICE_CONTACT_H
#define ICEDEM_PAIR_ICE_CONTACT_H

#include "pair.h"

#include "core/block_contact.h"

#include <string>

namespace LAMMPS_NS {

class ContactHistory;

class PairIceContact : public Pair {
 public:
  PairIceContact(class LAMMPS *);
  ~PairIceContact() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;

  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // per type pair, the coefficients the inner loop reads (one cache line)
  struct Coeff {
    double E = 0.0;         // Young's modulus
    double ktr = 0.0;       // k_t / k_n from nu
    double mu = 0.0;        // Coulomb friction
    double strength = 0.0;  // sigma_p (ice/contact) or K_Ic (ice/floe); 0 = none
    double zeta = 0.0;      // damping ratio
    double nu = 0.0;        // Poisson ratio (kept for output)
    double sqrt_ktr = 0.0;  // sqrt(k_t/k_n): gamma_t = gamma_n sqrt(k_t/k_n) at equal m*
    icedem::BlockCoeff law;    // ice/contact: the same values as the core law takes them
  };

  // history layout of one contact (after the partner tag)
  enum { H_XI0 = 0, H_XI1, H_XI2, H_DELTA_P, H_PLASTIC, H_SLIDING, H_NHIST };

 protected:
  PairIceContact(class LAMMPS *, const char *style);    // for derived styles: their name
  std::string style_name;
  const char *strength_label = "plastic limit sigma_p";
  const char *strength_symbol = "sigma_p";
  int maxpartner = 16;
  double mu_roll = 0.0;
  int dtcheck = 1;
  double thickness2d = 0.0;  // 2D contact-area thickness; 0 = 2 min(r_i, r_j)

  double **E = nullptr, **nu = nullptr, **mu = nullptr, **strength = nullptr, **zeta = nullptr;
  Coeff **coeffs = nullptr;
  double *maxrad = nullptr;

  ContactHistory *history = nullptr;
  class FixIceVelocities *velocities = nullptr;  // the velocities of the last evaluation
  double **vel = nullptr, **omg = nullptr;  // velocities the dashpots see (atom->v, or saved ones at setup)
  void prepare_velocities();
  int bonds_active = 0;     // a bonded system: special-weight and bond checks run per pair
  int skip_bonded = 0;      // bonded pairs are in the list: skip those joined by an intact bond
  int history_active = 0;   // friction or plasticity on: the history is kept
  int law_features = 0;     // friction * 4 + plasticity * 2 + rolling: the law compute() runs

  typedef void (PairIceContact::*EvalFn)();
  EvalFn evalfn = nullptr;
  template <int FRICTION, int PLASTIC, int ROLLING, int BONDS> void eval();

  virtual void allocate();
  void mix(int, int);
  void check_common(int need_dimension);
  void check_time_step();
  void watch_time_step();
  double dt_checked = 0.0;    // the time step the last check passed (0: check at the next evaluation)
  std::string instance_suffix();
  void warn_history_not_written();
  // upper bound of k_n / E for a type pair, from the per-type extremes gathered in init_style()
  virtual double stiffness_bound(int, int);
  double *minmass = nullptr;
  double **overlap_bound = nullptr;    // extract("overlap_bound"), filled when asked
  // the guard's contract (docs/fix_ice_guard.md): the largest overlap, as a fraction of the smaller
  // radius, the law promises per type pair (0 = none). ice/contact's plastic cap lets blocks slide
  // through each other at constant force, so with it no bound is promised; without it, only this
  // loose geometric one: the smaller block's centre does not enter the other
  static constexpr double GEOMETRIC_OVERLAP_BOUND = 1.0;
  virtual void fill_overlap_bound();
  int overlap_exempt_column = -1;    // extract("overlap_exempt"): svector column of single() whose
                                     // nonzero value exempts a contact from the bound (-1: none)
  int parse_common_keyword(int narg, char **arg, int iarg);
  void parse_coeff_values(int narg, char **arg, const char *strength_name, double values[5]);
  static bool bonded(int i, int j, const int *num_bond, int *const *bond_type,
                     tagint *const *bond_atom, const tagint *tag);
  // start of single(): clears svector and fforce; true when i and j touch and no intact bond
  // joins them (the rule compute() applies)
  bool single_in_contact(int i, int j, double rsq, double &fforce);
};

}    // namespace LAMMPS_NS

#endif
