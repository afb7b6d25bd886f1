/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: the base of the contact pair styles ice/contact and ice/floe
   (bookkeeping, not a style).

   What both share: the keywords maxpartner and dtcheck, the coefficients
   'pair_coeff I J E nu mu LIMIT zeta' (LIMIT: sigma_p or K_Ic) with their
   mixing, restart and data-file I/O, the bonded-pair rule, the contact
   history and the velocities of the last evaluation, the checks at init,
   the time-step check, and single()'s contact test. Each style adds its law.
   See docs/design.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_PAIR_ICE_BASE_H
#define ICEDEM_PAIR_ICE_BASE_H

#include "pair.h"

#include "core/vec3.h"

#include <string>

namespace LAMMPS_NS {

class ContactHistory;

class PairIceBase : public Pair {
 public:
  ~PairIceBase() override;

  void coeff(int, char **) override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void *extract(const char *, int &) override;
  // the critical contact step of the current masses and coefficients (collective); the stiffest
  // type pair to worst_i, worst_j when given
  double critical_step(int *worst_i = nullptr, int *worst_j = nullptr);
  double memory_usage() override;

  // what the 4th coefficient of pair_coeff is: a plastic pressure limit or a failure coefficient
  enum Limit { PLASTIC_PRESSURE, FAILURE_COEFFICIENT };

  // per type pair, the coefficients the inner loops read
  struct Coeff {
    double E = 0.0;         // Young's modulus
    double nu = 0.0;        // Poisson ratio (kept for output)
    double ktr = 0.0;       // k_t / k_n from nu
    double sqrt_ktr = 0.0;  // sqrt(k_t/k_n): gamma_t = gamma_n sqrt(k_t/k_n) at equal m*
    double mu = 0.0;        // Coulomb friction
    double sigma_p = 0.0;   // ice/contact: plastic limit (pressure); 0 = none
    double K_Ic = 0.0;      // ice/floe: compressive failure coefficient; 0 = never fails
    double zeta = 0.0;      // damping ratio
  };

  // what a law returns: the force on a (-f on b), the torques on a and b, the elastic energy, and
  // the states the counters count (marked: plastic for ice/contact, failed for ice/floe)
  // and its dissipative parts for compute ice/energy (core/block_contact.h, BlockForces): the
  // dashpots' forces on a and torques on a and b, and, advancing, the energy of this step's
  // plastic (or slip-surface) and Coulomb corrections and the tangential spring before and after
  struct Action {
    icedem::Vec3 f, tq_a, tq_b;
    double energy = 0.0;
    bool marked = false, sliding = false;
    icedem::Vec3 f_damp_n, f_damp_t, tq_damp_a, tq_damp_b;
    double plastic_work = 0.0, slip_work = 0.0, spring_before = 0.0, spring_after = 0.0;
  };

 protected:
  PairIceBase(class LAMMPS *, const char *style, const char *history_id, int nhist, Limit limit);
  std::string style_name;
  Limit limit;
  const char *strength_label = "plastic limit sigma_p";    // the 4th coefficient in messages
  const char *strength_symbol = "sigma_p";
  int maxpartner = 16;
  int dtcheck = 1;

  double **E = nullptr, **nu = nullptr, **mu = nullptr, **strength = nullptr, **zeta = nullptr;
  Coeff **coeffs = nullptr;
  double *maxrad = nullptr;

  ContactHistory *history = nullptr;
  class FixIceEnergy *ledger = nullptr;    // compute ice/energy's ledger, or none (found at init)
  int plastic_term = 0;     // the ledger's term of the law's plastic work (FixIceEnergy::Term)
  int spring_carrier = 0;   // the ledger's slot of this style's tangential springs (FixIceEnergy::Carrier)
  class FixIceVelocities *velocities = nullptr;  // the velocities of the last evaluation
  double **vel = nullptr, **omg = nullptr;  // velocities the dashpots see (atom->v, or saved ones at setup)
  void prepare_velocities();
  int bonds_active = 0;     // a bonded system: special-weight and bond checks run per pair
  int skip_bonded = 0;      // bonded pairs are in the list: skip those joined by an intact bond
  int history_active = 0;   // friction or plasticity on: the history is kept
  int law_features = 0;     // the switches of the law compute() runs (each style its own)


  virtual void allocate();
  // the style's own coefficients of type pair (i, j), after init_one has filled coeffs[i][j]
  virtual void set_law(int /*i*/, int /*j*/) {}
  void mix(int, int);
  void check_common(int need_dimension);
  void check_time_step();
  void watch_time_step();
  double dt_checked = 0.0;    // the time step the last check passed (0: check at the next evaluation)
  std::string instance_suffix();
  void warn_history_not_written();
  // upper bound of k_n / E for a type pair, from the per-type extremes gathered in init_style()
  virtual double stiffness_bound(int, int) = 0;
  double *minmass = nullptr;
  double **overlap_bound = nullptr;    // extract("overlap_bound"), filled when asked
  // the guard's contract (docs/fix_ice_guard.md): the largest overlap, as a fraction of the smaller
  // radius, the law promises per type pair (0 = none). ice/contact's plastic cap lets blocks slide
  // through each other at constant force, so with it no bound is promised; without it, only this
  // loose geometric one: the smaller block's centre does not enter the other
  static constexpr double GEOMETRIC_OVERLAP_BOUND = 1.0;
  virtual void fill_overlap_bound() = 0;
  void reset_overlap_bound(double value);
  int overlap_exempt_column = -1;    // extract("overlap_exempt"): svector column of single() whose
                                     // nonzero value exempts a contact from the bound (-1: none)
  int parse_common_keyword(int narg, char **arg, int iarg);
  void parse_coeff_values(int narg, char **arg, const char *strength_name, double values[5]);
  // one touching pair as the contact loop hands it to a style's law: local indices, the lower-ID
  // atom a and the other b, |x_i - x_j|^2, d = x_a - x_b, the history rows of both owners (hj:
  // none for a ghost j)
  struct Touch {
    int i = 0, j = 0, a = 0, b = 0;
    bool swap = false;
    double rsq = 0.0;
    icedem::Vec3 d;
    double *hi = nullptr, *hj = nullptr;
  };
  struct Counts {
    double contacts = 0.0, marked = 0.0, sliding = 0.0;
  };
  // compute ice/energy's events of one step, counted once over all ranks
  struct Events {
    double plastic = 0.0, slip = 0.0, spring_before = 0.0, spring_after = 0.0;
  };
  template <bool TORQUE> void tally_dissipation(const Touch &t, const Action &act, bool j_owned, Events &events);
  template <bool TORQUE, bool DIM3>
  void scatter(const Touch &t, const Action &act, bool j_owned, double **f, double **torque);
  template <bool HISTORY, bool DIM3> Touch touch_of(int i, int j, double rsq, short *hint);
  bool excluded(int i, int j, int jentry) const;
  void book_events(const Events &events);
  // the loop over the neighbour list of both styles (pair_ice_loop.h); TORQUE: the law has
  // torques; DIM3: 3D (else the plan view: x, y and the spin about z)
  template <bool HISTORY, bool BONDS, bool TORQUE, bool DIM3, class Law> Counts contact_loop(Law law);

  // start of single(): clears svector and fforce; true when i and j touch and no intact bond
  // joins them (the rule compute() applies)
  bool single_in_contact(int i, int j, double rsq, double &fforce);
};

}    // namespace LAMMPS_NS

#endif
