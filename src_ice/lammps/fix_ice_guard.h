/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ice/guard, the run guard.

   fix ID group ice/guard [every N] [overlap auto|none|F] [overlap/every N]
                          [ke N M f | ke no] [kemin E] [driven auto|none|group-ID]
                          [disc yes|no] [lost yes|no]

   Stops the run (error on all ranks, naming the step, the atom and the
   cause) on non-finite positions, velocities or forces, on an overlap
   beyond the bound the pair style's law promises, on an atom about to
   leave through a fixed boundary, and on runaway kinetic energy (the
   criterion of core/guard.h). It never changes a force or a velocity.
   Global vector (3): largest overlap fraction found by the overlap checks
   of this run,
   kinetic energy at the last sample, unexplained energy at the last
   energy check. See docs/fix_ice_guard.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_GUARD_H
#define ICEDEM_FIX_ICE_GUARD_H

#include "fix.h"

#include "core/guard.h"

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixIceGuard : public Fix {
 public:
  FixIceGuard(class LAMMPS *, int, char **);
  ~FixIceGuard() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void pre_exchange() override;
  void pre_reverse(int, int) override;
  void end_of_step() override;
  double compute_vector(int) override;

 private:
  static constexpr int DEFAULT_EVERY = 10;
  static constexpr int DEFAULT_OVERLAP_EVERY = 100;
  static constexpr bigint DEFAULT_WINDOW = 1000;

  int every = DEFAULT_EVERY;
  int overlap_every = DEFAULT_OVERLAP_EVERY;
  enum { OVERLAP_AUTO, OVERLAP_NONE, OVERLAP_FIXED };
  int overlap_mode = OVERLAP_AUTO;
  double overlap_fixed = 0.0;
  int ke_check = 1;
  icedem::RunawayLimits limits;
  bigint window = DEFAULT_WINDOW;
  enum { DRIVEN_AUTO, DRIVEN_NONE, DRIVEN_GROUP };
  int driven_mode = DRIVEN_AUTO;
  std::string driven_group;
  int drivenbit = 0;
  int integbit = 0;    // atoms integrated from their forces (not driven)
  int disc = -1;    // -1: disc inertia in 2D, sphere in 3D
  int lost_check = 1;

  // the pair styles whose overlaps are checked, with the bound array and exemption column
  struct Watched {
    class Pair *pair;
    std::string name;
    double **bound;
    int exempt_column;
  };
  std::vector<Watched> watched;

  // energy bookkeeping
  std::string id_pe;
  class Compute *c_pe = nullptr;
  double inertia = 0.4;
  int sum_ghosts = 0;    // newton on: pair and bond forces on ghosts belong to their owners' work
  std::deque<std::pair<bigint, double>> ke_window;
  double u_last = 0.0;
  enum { UNARMED, ARMING, ARMED };
  int state = UNARMED;
  bigint base_step = -1, next_check = -1;
  icedem::EnergySample base;
  double w_local = 0.0;      // this rank's external work since the base step
  double p_int_local = 0.0;  // this step's power of pair and bond forces (pre_reverse)
  int accumulating = 0;

  double max_overlap = 0.0, last_ke = 0.0, last_unexplained = 0.0;

  void check_finite(const char *when, int positions_only);
  void check_lost();
  void check_overlaps();
  void stop_on_overlap(double worst_frac, const double mine[2], double detail[4]);
  void sample_energy();
  double kinetic_energy(double &ke_max, int &tag_max);
  bool stored_energy(double &u);
  void plan_energy(bigint step);
  double power_total();
  double power_internal();
  bool is_bonded(int i, int j) const;
  bool radius_ok() const;
  void stop_runaway(const icedem::EnergySample &now, double unexplained);
};

}    // namespace LAMMPS_NS

#endif
