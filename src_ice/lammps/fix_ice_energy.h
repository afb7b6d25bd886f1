/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ICE/ENERGY, the internal ledger of the energy each style
   dissipates, by mechanism (ID ICE_ENERGY). Created by compute ice/energy
   (use()); the styles find it at init (find()) and report to it.

   Two kinds of entries (docs/compute_ice_energy.md):
   * the work of a dissipative force (dashpot, drag): a style adds the force
     and torque the mechanism puts on each owned atom to a per-atom record;
     at the end of the step, after the second half kick, P(n) = sum_i (F_i .
     v_i(n) + T_i . omega_i(n)) with the full-step velocities, and the
     mechanism's sum grows by -dt (P(n-1) + P(n))/2: the work velocity Verlet
     really does with it over the step (trapezoidal in the full-step
     velocities, exact up to dt^2 |F|^2/(8m), which does not accumulate);
   * an event's energy (a plastic or slip correction, a broken bond), added
     by the owner of the lower-ID atom of the pair.

   Per rank: the sums and the spring energy each contact style carries into
   the next step (for the contacts that end). The restart file holds their
   sums over ranks.
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_ENERGY_H
#define ICEDEM_FIX_ICE_ENERGY_H

#include "fix.h"

#include "core/vec3.h"

#include <vector>

namespace LAMMPS_NS {

class FixIceEnergy : public Fix {
 public:
  static constexpr const char *ID = "ICE_ENERGY";
  // the output order of compute ice/energy
  enum Term { NORMAL_DAMPING = 0, TANGENTIAL, PLASTIC, FLOE_SLIP, BOND_DAMPING, BOND_BREAK, DRAG, NTERM };
  // the terms that are the work of a force, and their blocks of 6 (force, torque) in the record
  enum Work { WORK_NORMAL = 0, WORK_TANGENTIAL, WORK_BOND, WORK_DRAG, NWORK };
  // the contact styles whose springs are carried from step to step
  enum Carrier { CONTACT_SPRINGS = 0, FLOE_SPRINGS, NCARRIER };

  static FixIceEnergy *use(class LAMMPS *lmp);     // the one instance, created on first use
  static FixIceEnergy *find(class LAMMPS *lmp);    // the instance, or nullptr when none

  FixIceEnergy(class LAMMPS *, int, char **);
  ~FixIceEnergy() override;
  int setmask() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void min_pre_force(int) override;
  void setup(int) override;
  void end_of_step() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  static constexpr int NRECORD = 6 * NWORK;    // doubles per atom of the record

  // owned atom i: add the force f and torque t that mechanism w puts on it at this evaluation
  void add_work(Work w, int i, const icedem::Vec3 &f, const icedem::Vec3 &t)
  {
    if (!touched[i]) open_row(i);
    double *row = record[i] + 6 * w;
    row[0] += f.x, row[1] += f.y, row[2] += f.z;
    row[3] += t.x, row[4] += t.y, row[5] += t.z;
  }
  // a force a fix adds in its setup() (after this fix's setup may have run): its power at the
  // start of the run
  void add_setup_work(Work w, int i, const icedem::Vec3 &f, const icedem::Vec3 &t);
  // an event's dissipated energy, counted once over all ranks by the caller
  void add(Term t, double e) { sums[t] += e; }
  // a contact style at the end of an advancing evaluation: 'before' is the spring energy its
  // contacts brought into this step, 'after' what they hold now; what the last step held and no
  // contact brought in belonged to contacts that ended (term TANGENTIAL)
  void carry_springs(Carrier c, double before, double after);

  // this rank's sums, in the order of Term
  const double *rank_sums() const { return sums; }

 private:
  double sums[NTERM] = {};
  double carried[NCARRIER] = {};
  bool primed[NCARRIER] = {};    // carried[] holds a previous step's springs
  // per owned atom: NWORK blocks of force and torque, valid where touched[i] (the atoms a
  // mechanism reported this evaluation, listed in opened): most atoms of a scene (frozen floes,
  // intact ice out of contact) have none, and are neither cleared nor summed
  double **record = nullptr;
  char *touched = nullptr;
  std::vector<int> opened;
  int nmax_record = 0;
  void open_row(int i);
  double power_last[NWORK] = {};    // sum_i F_i . v_i + T_i . omega_i at the last evaluation
  bool setup_closed = false;        // power_last holds the setup's evaluation
  void clear_record();
  void power(double *p) const;
};

}    // namespace LAMMPS_NS

#endif
