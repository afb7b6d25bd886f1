/* ----------------------------------------------------------------------
   IceDEM: fix ice/guard, the energy check: kinetic, stored and input power,
   and the stop on a runaway the inputs do not explain. See fix_ice_guard.h
   and docs/fix_ice_guard.md.
------------------------------------------------------------------------- */

#include "fix_ice_guard.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;

static const char *const STYLE = "Fix ice/guard";

double FixIceGuard::kinetic_energy(double &ke_max, int &tag_max)
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  double **v = atom->v;
  double **omega = atom->omega_flag ? atom->omega : nullptr;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *radius = atom->radius_flag ? atom->radius : nullptr;
  double sum = 0.0;
  struct {
    double value;
    int tag;
  } loc{-1.0, 0}, glob;
  for (int i = 0; i < nlocal; i++) {
    const double m = rmass ? rmass[i] : atom->mass[type[i]];
    double e = 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    if (omega && radius)
      e += 0.5 * inertia * m * radius[i] * radius[i] *
          (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]);
    sum += e;
    if (e > loc.value) {
      loc.value = e;
      loc.tag = static_cast<int>(atom->tag[i]);
    }
  }
  double total = 0.0;
  MPI_Allreduce(&sum, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&loc, &glob, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  ke_max = glob.value;
  tag_max = glob.tag;
  return total * force->mvv2e;
}

bool FixIceGuard::stored_energy(double &u)
{
  if (!force->pair && !force->bond) {
    u = 0.0;
    return true;
  }
  if (update->eflag_global != update->ntimestep) return false;
  u = c_pe->compute_scalar();
  return true;
}

void FixIceGuard::plan_energy(bigint step)
{
  if (force->pair || force->bond) c_pe->addstep(step);
}

// power of pair and bond forces and torques at the half-step velocities (before fixes add theirs)
double FixIceGuard::power_internal()
{
  const int n = sum_ghosts ? atom->nlocal + atom->nghost : atom->nlocal;
  double **v = atom->v, **f = atom->f;
  double **omega = atom->omega_flag ? atom->omega : nullptr;
  double **torque = atom->torque_flag ? atom->torque : nullptr;
  double p = 0.0;
  for (int i = 0; i < n; i++) {
    p += f[i][0] * v[i][0] + f[i][1] * v[i][1] + f[i][2] * v[i][2];
    if (omega && torque) p += torque[i][0] * omega[i][0] + torque[i][1] * omega[i][1] + torque[i][2] * omega[i][2];
  }
  return p;
}

// power of all forces and torques on the atoms integrated from them, at the half-step velocities:
// velocity Verlet gives v(n+1/2) = v(n+1) - (dt/2) f/m, so f.v(n+1/2) = f.v - (dt/2) |f|^2/m
double FixIceGuard::power_total()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  double **v = atom->v, **f = atom->f;
  double **omega = atom->omega_flag ? atom->omega : nullptr;
  double **torque = atom->torque_flag ? atom->torque : nullptr;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *radius = atom->radius_flag ? atom->radius : nullptr;
  const double hdt = 0.5 * update->dt * force->ftm2v;
  double p = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & integbit)) continue;
    const double m = rmass ? rmass[i] : atom->mass[type[i]];
    p += f[i][0] * v[i][0] + f[i][1] * v[i][1] + f[i][2] * v[i][2] -
        hdt * (f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) / m;
    if (omega && torque && radius) {
      const double inv = 1.0 / (inertia * m * radius[i] * radius[i]);
      p += torque[i][0] * omega[i][0] + torque[i][1] * omega[i][1] + torque[i][2] * omega[i][2] -
          hdt * (torque[i][0] * torque[i][0] + torque[i][1] * torque[i][1] + torque[i][2] * torque[i][2]) * inv;
    }
  }
  return p;
}

// The runaway check (core/guard.h). Unarmed, every N steps only the kinetic energy is sampled;
// when it grew N times within the window, the energy bookkeeping is armed: the stored energy is
// tallied on the next step (the base) and on every N-th step after, and the external work is
// summed on every step between them, for at most M steps.
void FixIceGuard::sample_energy()
{
  const bigint step = update->ntimestep;
  if (state == ARMING && step == base_step) {
    double u;
    if (!stored_energy(u)) {    // not tallied: try again on the next step
      base_step = step + 1;
      plan_energy(base_step);
      return;
    }
    int tag_max;
    double ke_max;
    base.ke = kinetic_energy(ke_max, tag_max);
    base.u = u;
    base.w_ext = 0.0;
    w_local = 0.0;
    u_last = u;
    accumulating = 1;
    state = ARMED;
    next_check = step + every;
    plan_energy(next_check);
    return;
  }
  if (state == ARMED && step == next_check) {
    double u;
    const bool have_u = stored_energy(u);
    int tag_max;
    double ke_max;
    icedem::EnergySample now;
    now.ke = kinetic_energy(ke_max, tag_max);
    last_ke = now.ke;
    if (have_u) {
      now.u = u;
      u_last = u;
      MPI_Allreduce(&w_local, &now.w_ext, 1, MPI_DOUBLE, MPI_SUM, world);
      now.w_ext *= force->mvv2e;
      last_unexplained = icedem::unexplained_energy(base, now);
      if (icedem::runaway(base, now, limits)) stop_runaway(now, last_unexplained);
    }
    if (step - base_step + every > window) {
      state = UNARMED;
      accumulating = 0;
    } else {
      next_check = step + every;
      plan_energy(next_check);
    }
    ke_window.emplace_back(step, now.ke);
    while (!ke_window.empty() && ke_window.front().first < step - window) ke_window.pop_front();
    return;
  }
  if (state != UNARMED || step % every != 0) return;

  int tag_max;
  double ke_max;
  const double ke = kinetic_energy(ke_max, tag_max);
  last_ke = ke;
  while (!ke_window.empty() && ke_window.front().first < step - window) ke_window.pop_front();
  double kmin = DBL_MAX;
  for (const auto &s : ke_window) kmin = std::min(kmin, s.second);
  ke_window.emplace_back(step, ke);
  if (kmin == DBL_MAX) return;
  if (icedem::growth_suspect(ke, kmin, u_last, limits) && step < update->laststep) {
    state = ARMING;
    base_step = step + 1;
    plan_energy(base_step);
  }
}

void FixIceGuard::stop_runaway(const icedem::EnergySample &now, double unexplained)
{
  int tag_max;
  double ke_max;
  kinetic_energy(ke_max, tag_max);
  const double ref = icedem::runaway_reference(base, limits);
  error->all(FLERR,
             "{} {}: step {}: runaway kinetic energy: it grew from {:.6g} at step {} to {:.6g} ({:.3g} times "
             "the reference {:.6g}; limit {:.3g}), and {:.6g} of that gain ({:.0f} %, limit {:.0f} %) is paid "
             "for neither by external work ({:.6g}) nor by stored energy released ({:.6g}); atom {} has the "
             "largest kinetic energy ({:.6g}). Reduce the timestep, or check the damping and the forcing; the "
             "run is stopped",
             STYLE, id, update->ntimestep, base.ke, base_step, now.ke, now.ke / ref, ref, limits.growth,
             unexplained, 100.0 * unexplained / (now.ke - base.ke), 100.0 * limits.unexplained, now.w_ext,
             base.u - now.u, tag_max, ke_max * force->mvv2e);
}
