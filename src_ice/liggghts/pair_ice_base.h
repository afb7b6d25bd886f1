/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: the base of the contact pair styles ice/contact and
   ice/floe (bookkeeping, not a style), as in the LAMMPS adapter: the
   keywords maxpartner and dtcheck, the coefficients 'pair_coeff I J E nu mu
   LIMIT zeta' (LIMIT: sigma_p or K_Ic) with their mixing and restart I/O,
   the contact history and the velocities of the last evaluation, the checks
   at init, and the time-step check. Each style adds its law.
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_PAIR_ICE_BASE_H
#define ICEDEM_LIGGGHTS_PAIR_ICE_BASE_H

#include "pair.h"

#include <cstdio>
#include <string>

namespace LAMMPS_NS {

class ContactHistory;
class FixIceVelocities;

class PairIceBase : public Pair {
 public:
  ~PairIceBase();
  void coeff(int, char **);
  double init_one(int, int);
  void write_restart(FILE *);
  void read_restart(FILE *, const int, const int);
  double memory_usage();

 protected:
  // style: "ice/contact"; limit: the 4th coefficient's symbol and name (sigma_p, plastic limit ...)
  PairIceBase(class LAMMPS *, const char *style, const char *history_id, int nhist, const char *limit_symbol,
              const char *limit_name);
  std::string style_name;    // "Pair style ice/..."
  const char *limit_symbol, *limit_name;
  int maxpartner = 16;
  int dtcheck = 1;
  double **E = nullptr, **nu = nullptr, **mu = nullptr, **strength = nullptr, **zeta = nullptr;
  double *maxrad = nullptr, *minmass = nullptr;    // per type, over all atoms at init

  ContactHistory *history = nullptr;
  FixIceVelocities *velocities = nullptr;
  double **vel = nullptr, **omg = nullptr;    // the velocities the dashpots see (prepare_velocities)

  virtual void allocate();
  // the style's own coefficients of type pair (i, j), after init_one has set the mixed ones
  virtual void set_law(int i, int j) = 0;
  // upper bound of k_n / E of a type pair, from the per-type extremes
  virtual double stiffness_bound(int i, int j) = 0;
  // a shared keyword at arg[iarg] (maxpartner, dtcheck): the number of words used, else 0
  int parse_common_keyword(int narg, char **arg, int iarg);
  void mix(int, int);
  // at init_style: the engine settings every contact style needs, the per-type extremes, the
  // neighbour request, the record of velocities; need_dimension 0: any
  void check_common(int need_dimension);
  // at compute(): energy/virial setup, the time-step check (at a run's setup and when dt changes),
  // and the velocities (atom->v, or at a continued run's setup the saved ones, owned and ghost)
  void begin_compute(int eflag, int vflag);
  // restart files: the shared keywords, then the style's (write/read_restart_settings), then the
  // coefficients
  void read_or_fail(void *dst, size_t size, FILE *fp);

 private:
  double dt_checked = 0.0;
  void check_time_step();
};

}    // namespace LAMMPS_NS

#endif
