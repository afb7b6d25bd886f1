/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: the base of the contact pair styles, see pair_ice_base.h
------------------------------------------------------------------------- */

#include "pair_ice_base.h"

#include "contact_history.h"
#include "fix_ice_velocities.h"
#include "ice_compat.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include "core/contact.h"
#include "core/timestep.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;
using namespace icedem_liggghts;

PairIceBase::PairIceBase(LAMMPS *lmp, const char *style, const char *history_id, int nhist, const char *symbol,
                         const char *name) :
    Pair(lmp), style_name(std::string("Pair style ") + style), limit_symbol(symbol), limit_name(name)
{
  require_si_units(lmp, style_name);
  single_enable = 0;
  restartinfo = 1;
  no_virial_fdotr_compute = 1;
  nextra = 3;    // contacts, plastic (ice/contact) or failed (ice/floe) contacts, sliding contacts
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  history = new ContactHistory(lmp, style, history_id, nhist);
}

PairIceBase::~PairIceBase()
{
  delete[] pvector;
  delete history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(mu);
    memory->destroy(strength);
    memory->destroy(zeta);
    delete[] maxrad;
    delete[] minmass;
  }
}

void PairIceBase::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(E, n, n, "pair:E");
  memory->create(nu, n, n, "pair:nu");
  memory->create(mu, n, n, "pair:mu");
  memory->create(strength, n, n, "pair:strength");
  memory->create(zeta, n, n, "pair:zeta");
  maxrad = new double[n];
  minmass = new double[n];
  for (int i = 0; i < n; i++) maxrad[i] = minmass[i] = 0.0;
}

int PairIceBase::parse_common_keyword(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  if (key != "maxpartner" && key != "dtcheck") return 0;
  if (iarg + 1 >= narg) fail(lmp, FLERR, "{}: keyword '{}' needs 1 value(s)", style_name, key);
  if (key == "maxpartner") {
    maxpartner = integer(lmp, style_name, "keyword maxpartner", arg[iarg + 1]);
    if (maxpartner < 1 || maxpartner > 1000)
      fail(lmp, FLERR, "{}: maxpartner must be in [1, 1000], got {}", style_name, maxpartner);
  } else {
    dtcheck = logical(lmp, style_name, "keyword dtcheck", arg[iarg + 1]);
  }
  return 2;
}

void PairIceBase::coeff(int narg, char **arg)
{
  if (narg != 7)
    fail(lmp, FLERR, "{}: pair_coeff needs 7 arguments 'I J E nu mu {} zeta', got {}", style_name, limit_symbol,
         narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  force->bounds(arg[0], atom->ntypes, ilo, ihi);
  force->bounds(arg[1], atom->ntypes, jlo, jhi);
  const char *names[5] = {"Young's modulus E", "Poisson ratio nu", "friction coefficient mu", limit_name,
                          "damping ratio zeta"};
  double val[5];
  for (int k = 0; k < 5; k++)
    val[k] = number(lmp, style_name, format("{} (pair_coeff arg {})", names[k], k + 3), arg[k + 2]);
  if (!(val[0] > 0.0))
    fail(lmp, FLERR, "{}: {} must be > 0, got {} (pair_coeff arg 3)", style_name, names[0], val[0]);
  if (!(val[1] > -1.0 && val[1] <= 0.5))
    fail(lmp, FLERR, "{}: {} must be in (-1, 0.5], got {} (pair_coeff arg 4)", style_name, names[1], val[1]);
  if (!(val[2] >= 0.0))
    fail(lmp, FLERR, "{}: {} must be >= 0, got {} (pair_coeff arg 5)", style_name, names[2], val[2]);
  if (!(val[3] >= 0.0))
    fail(lmp, FLERR, "{}: {} must be >= 0 (0 = no limit), got {} (pair_coeff arg 6)", style_name, names[3],
         val[3]);
  if (!(val[4] >= 0.0 && val[4] < 1.0))
    fail(lmp, FLERR, "{}: {} must be in [0, 1), got {} (pair_coeff arg 7)", style_name, names[4], val[4]);
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      E[i][j] = val[0];
      nu[i][j] = val[1];
      mu[i][j] = val[2];
      strength[i][j] = val[3];
      zeta[i][j] = val[4];
      setflag[i][j] = 1;
    }
}

// I != J without pair_coeff, as the LAMMPS adapter (docs/pair_ice_contact.md): E harmonic mean, nu
// arithmetic mean, mu and zeta geometric means, the limit the smaller of the two non-zero values
void PairIceBase::mix(int i, int j)
{
  E[i][j] = 2.0 * E[i][i] * E[j][j] / (E[i][i] + E[j][j]);
  nu[i][j] = 0.5 * (nu[i][i] + nu[j][j]);
  mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
  zeta[i][j] = std::sqrt(zeta[i][i] * zeta[j][j]);
  const double si = strength[i][i], sj = strength[j][j];
  strength[i][j] = (si > 0.0 && sj > 0.0) ? std::min(si, sj) : std::max(si, sj);
}

void PairIceBase::check_common(int need_dimension)
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail(lmp, FLERR, "{} requires per-atom radius, mass, omega and torque: use atom_style sphere", style_name);
  if (need_dimension && domain->dimension != need_dimension)
    fail(lmp, FLERR, "{} is for {}D runs only (dimension {})", style_name, need_dimension, need_dimension);
  if (force->newton_pair)
    fail(lmp, FLERR, "{} requires newton_pair off, so that each owner keeps its own copy of the contact history: "
         "use 'newton off'", style_name);
  if (!comm->ghost_velocity)
    fail(lmp, FLERR, "{} needs ghost-atom velocities: use 'communicate single vel yes'", style_name);
  if (atom->molecular)
    fail(lmp, FLERR, "{}: bonded systems are not supported in LIGGGHTS (docs/liggghts.md)", style_name);

  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i + 1; j <= n; j++)
      if (!setflag[i][j]) mix(i, j);
  // per-type largest radius and smallest mass, for the cutoff and the time-step check
  std::vector<double> rloc(n + 1, 0.0), mloc(n + 1, -DBL_MAX);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rloc[t] = std::max(rloc[t], atom->radius[i]);
    mloc[t] = std::max(mloc[t], -atom->rmass[i]);
  }
  MPI_Allreduce(rloc.data(), maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mloc.data(), minmass, n + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int t = 0; t <= n; t++) minmass[t] = -minmass[t];

  neighbor->request(this);    // a half list; with newton off, a pair across ranks is listed on both
  velocities = FixIceVelocities::use(lmp, style_name.c_str());
  dt_checked = 0.0;
}

double PairIceBase::init_one(int i, int j)
{
  if (!setflag[i][j]) mix(i, j);
  E[j][i] = E[i][j];
  nu[j][i] = nu[i][j];
  mu[j][i] = mu[i][j];
  strength[j][i] = strength[i][j];
  zeta[j][i] = zeta[i][j];
  set_law(i, j);
  if (i != j) set_law(j, i);
  // contact reaches at most the sum of the largest radii of the two types
  return maxrad[i] + maxrad[j];
}

void PairIceBase::begin_compute(int eflag, int vflag)
{
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = vflag_fdotr = 0;
  if (dtcheck && update->dt != dt_checked) check_time_step();
  vel = atom->v;
  omg = atom->omega;
  if (update->setupflag) velocities->setup_velocities(vel, omg);
}

// the critical step over all type pairs, as the LAMMPS adapter checks it (docs/pair_ice_contact.md):
// the smaller of the normal and tangential modes' contact_critical_step (core/timestep.h) for the
// stiffest k_n (stiffness_bound) and the lightest atoms. Collective.
void PairIceBase::check_time_step()
{
  const int n = atom->ntypes;
  double worst = DBL_MAX;
  int wi = 0, wj = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      const double s = stiffness_bound(i, j);
      if (s <= 0.0 || minmass[i] <= 0.0 || minmass[j] <= 0.0) continue;
      const double meff = icedem::effective_mass(minmass[i], minmass[j]);
      const double kn = E[i][j] * s;
      const double kt = kn * icedem::tangential_stiffness_ratio(nu[i][j]);
      const double dt_n = icedem::contact_critical_step(kn / meff, icedem::dashpot(zeta[i][j], kn, meff) / meff);
      const double dt_t = icedem::contact_critical_step(
          icedem::kTangentialModeFactor * kt / meff,
          icedem::kTangentialModeFactor * icedem::dashpot(zeta[i][j], kt, meff) / meff);
      if (std::min(dt_n, dt_t) < worst) {
        worst = std::min(dt_n, dt_t);
        wi = i;
        wj = j;
      }
    }
  if (update->dt > worst)
    fail(lmp, FLERR, "{}: timestep {:.10g} exceeds the critical contact step {:.10g} (ratio {:.4f}) of types {} {} "
         "(stiffest pair, lightest atoms, normal and tangential modes with damping ratio {}); reduce the timestep "
         "or use pair_style keyword 'dtcheck no'", style_name, update->dt, worst, update->dt / worst, wi, wj,
         zeta[wi][wj]);
  dt_checked = update->dt;
}

void PairIceBase::read_or_fail(void *dst, size_t size, FILE *fp)
{
  if (fread(dst, size, 1, fp) != 1) fail_one(lmp, FLERR, "{}: the restart file ends early", style_name);
}

void PairIceBase::write_restart(FILE *fp)
{
  fwrite(&maxpartner, sizeof(int), 1, fp);
  fwrite(&dtcheck, sizeof(int), 1, fp);
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        double vals[5] = {E[i][j], nu[i][j], mu[i][j], strength[i][j], zeta[i][j]};
        fwrite(vals, sizeof(double), 5, fp);
      }
    }
}

void PairIceBase::read_restart(FILE *fp, const int major, const int minor)
{
  if (comm->me == 0) {
    read_or_fail(&maxpartner, sizeof(int), fp);
    read_or_fail(&dtcheck, sizeof(int), fp);
  }
  MPI_Bcast(&maxpartner, 1, MPI_INT, 0, world);
  MPI_Bcast(&dtcheck, 1, MPI_INT, 0, world);
  read_restart_settings(fp, major, minor);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) read_or_fail(&setflag[i][j], sizeof(int), fp);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double vals[5];
      if (comm->me == 0) read_or_fail(vals, 5 * sizeof(double), fp);
      MPI_Bcast(vals, 5, MPI_DOUBLE, 0, world);
      E[i][j] = vals[0];
      nu[i][j] = vals[1];
      mu[i][j] = vals[2];
      strength[i][j] = vals[3];
      zeta[i][j] = vals[4];
    }
}

double PairIceBase::memory_usage()
{
  const int n = atom->ntypes + 1;
  return static_cast<double>(n) * n * (5 * sizeof(double) + sizeof(int));
}
