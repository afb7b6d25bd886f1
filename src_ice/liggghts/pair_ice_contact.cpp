/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: pair_style ice/contact, see pair_ice_contact.h
------------------------------------------------------------------------- */

#include "pair_ice_contact.h"

#include "contact_history.h"
#include "fix_ice_velocities.h"
#include "ice_compat.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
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
using icedem::Vec3;

static const char *const STYLE = "Pair style ice/contact";

PairIceContact::PairIceContact(LAMMPS *lmp) : Pair(lmp)
{
  require_si_units(lmp, STYLE);
  single_enable = 0;
  restartinfo = 1;
  no_virial_fdotr_compute = 1;
  nextra = 3;    // contacts, plastic contacts, sliding contacts
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  history = new ContactHistory(lmp, "ice/contact", "ICE_CONTACT_HISTORY", H_NHIST);
}

PairIceContact::~PairIceContact()
{
  delete[] pvector;
  delete history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(mu);
    memory->destroy(sigma_p);
    memory->destroy(zeta);
    memory->destroy(laws);
    delete[] maxrad;
    delete[] minmass;
  }
}

void PairIceContact::allocate()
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
  memory->create(sigma_p, n, n, "pair:sigma_p");
  memory->create(zeta, n, n, "pair:zeta");
  memory->create(laws, n, n, "pair:laws");
  maxrad = new double[n];
  minmass = new double[n];
  for (int i = 0; i < n; i++) maxrad[i] = minmass[i] = 0.0;
}

void PairIceContact::settings(int narg, char **arg)
{
  int iarg = 0;
  auto need = [&](const char *key) {
    if (iarg + 1 >= narg) fail(lmp, FLERR, "{}: keyword '{}' needs 1 value(s)", STYLE, key);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    need(arg[iarg]);
    if (key == "maxpartner") {
      maxpartner = integer(lmp, STYLE, "keyword maxpartner", arg[iarg + 1]);
      if (maxpartner < 1 || maxpartner > 1000)
        fail(lmp, FLERR, "{}: maxpartner must be in [1, 1000], got {}", STYLE, maxpartner);
    } else if (key == "dtcheck") {
      dtcheck = logical(lmp, STYLE, "keyword dtcheck", arg[iarg + 1]);
    } else if (key == "rolling") {
      mu_roll = number(lmp, STYLE, "rolling friction mu_r", arg[iarg + 1]);
      if (mu_roll < 0.0) fail(lmp, FLERR, "{}: rolling friction mu_r must be >= 0, got {}", STYLE, mu_roll);
    } else if (key == "thickness") {
      thickness2d = number(lmp, STYLE, "keyword thickness", arg[iarg + 1]);
      if (thickness2d <= 0.0) fail(lmp, FLERR, "{}: thickness must be > 0, got {}", STYLE, thickness2d);
      if (domain->dimension != 2)
        fail(lmp, FLERR, "{}: keyword thickness (the depth of a 2d contact) applies to 2d runs only; this run "
             "is 3d, where the contact area follows from the overlap", STYLE);
    } else if (key == "core") {
      core = number(lmp, STYLE, "keyword core", arg[iarg + 1]);
      if (!(core > 0.0 && core < 0.5))
        fail(lmp, FLERR, "{}: core (the crushable overlap, as a fraction of the smaller diameter) must be in "
             "(0, 0.5), got {}", STYLE, core);
    } else {
      fail(lmp, FLERR, "{}: unknown keyword '{}' (expected maxpartner, rolling, thickness, core or dtcheck)",
           STYLE, key);
    }
    iarg += 2;
  }
}

void PairIceContact::coeff(int narg, char **arg)
{
  if (narg != 7)
    fail(lmp, FLERR, "{}: pair_coeff needs 7 arguments 'I J E nu mu sigma_p zeta', got {}", STYLE, narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  force->bounds(arg[0], atom->ntypes, ilo, ihi);
  force->bounds(arg[1], atom->ntypes, jlo, jhi);
  const char *names[5] = {"Young's modulus E", "Poisson ratio nu", "friction coefficient mu",
                          "plastic limit sigma_p", "damping ratio zeta"};
  double val[5];
  for (int k = 0; k < 5; k++)
    val[k] = number(lmp, STYLE, format("{} (pair_coeff arg {})", names[k], k + 3), arg[k + 2]);
  if (!(val[0] > 0.0)) fail(lmp, FLERR, "{}: {} must be > 0, got {} (pair_coeff arg 3)", STYLE, names[0], val[0]);
  if (!(val[1] > -1.0 && val[1] <= 0.5))
    fail(lmp, FLERR, "{}: {} must be in (-1, 0.5], got {} (pair_coeff arg 4)", STYLE, names[1], val[1]);
  if (!(val[2] >= 0.0)) fail(lmp, FLERR, "{}: {} must be >= 0, got {} (pair_coeff arg 5)", STYLE, names[2], val[2]);
  if (!(val[3] >= 0.0))
    fail(lmp, FLERR, "{}: {} must be >= 0 (0 = no limit), got {} (pair_coeff arg 6)", STYLE, names[3], val[3]);
  if (!(val[4] >= 0.0 && val[4] < 1.0))
    fail(lmp, FLERR, "{}: {} must be in [0, 1), got {} (pair_coeff arg 7)", STYLE, names[4], val[4]);
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      E[i][j] = val[0];
      nu[i][j] = val[1];
      mu[i][j] = val[2];
      sigma_p[i][j] = val[3];
      zeta[i][j] = val[4];
      setflag[i][j] = 1;
    }
}

// I != J without pair_coeff: as the LAMMPS adapter (docs/pair_ice_contact.md): E harmonic mean, nu
// arithmetic mean, mu and zeta geometric means, sigma_p the smaller of the two non-zero values
void PairIceContact::mix(int i, int j)
{
  E[i][j] = 2.0 * E[i][i] * E[j][j] / (E[i][i] + E[j][j]);
  nu[i][j] = 0.5 * (nu[i][i] + nu[j][j]);
  mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
  zeta[i][j] = std::sqrt(zeta[i][i] * zeta[j][j]);
  const double si = sigma_p[i][i], sj = sigma_p[j][j];
  sigma_p[i][j] = (si > 0.0 && sj > 0.0) ? std::min(si, sj) : std::max(si, sj);
}

void PairIceContact::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail(lmp, FLERR, "{} requires per-atom radius, mass, omega and torque: use atom_style sphere", STYLE);
  if (force->newton_pair)
    fail(lmp, FLERR, "{} requires newton_pair off, so that each owner keeps its own copy of the contact "
         "history: use 'newton off'", STYLE);
  if (!comm->ghost_velocity)
    fail(lmp, FLERR, "{} needs ghost-atom velocities: use 'communicate single vel yes'", STYLE);
  if (atom->molecular)
    fail(lmp, FLERR, "{}: bonded systems are not supported in LIGGGHTS (docs/liggghts.md)", STYLE);
  gather_type_extremes();

  const int n = atom->ntypes;
  int friction = 0, plastic = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j]) mix(i, j);
      if (mu[i][j] > 0.0) friction = 1;
      if (sigma_p[i][j] > 0.0) plastic = 1;
    }
  history_active = friction || plastic;
  history->init(maxpartner);
  // the code path is chosen here, once: disabled features cost nothing per pair
  features = friction * 8 + plastic * 4 + (mu_roll > 0.0 ? 2 : 0) + (plastic && core > 0.0 ? 1 : 0);
  evalfn = pick(features, std::make_integer_sequence<int, 16>{});

  neighbor->request(this);    // a half list; with newton off, a pair across ranks is listed on both
  velocities = FixIceVelocities::use(lmp, STYLE);
  dt_checked = 0.0;
}

// per-type largest radius and smallest mass, for the cutoff and the time-step check
void PairIceContact::gather_type_extremes()
{
  const int n = atom->ntypes;
  std::vector<double> rloc(n + 1, 0.0), mloc(n + 1, -DBL_MAX);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rloc[t] = std::max(rloc[t], atom->radius[i]);
    mloc[t] = std::max(mloc[t], -atom->rmass[i]);
  }
  MPI_Allreduce(rloc.data(), maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mloc.data(), minmass, n + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int t = 0; t <= n; t++) minmass[t] = -minmass[t];
}

template <int... B>
PairIceContact::EvalFn PairIceContact::pick(int f, std::integer_sequence<int, B...>)
{
  static constexpr EvalFn table[] = {&PairIceContact::eval<(B & 8) != 0, (B & 4) != 0, (B & 2) != 0, (B & 1) != 0>...};
  return table[f];
}

double PairIceContact::init_one(int i, int j)
{
  if (!setflag[i][j]) mix(i, j);
  for (auto p : {std::make_pair(i, j), std::make_pair(j, i)}) {
    const int a = p.first, b = p.second;
    E[a][b] = E[i][j];
    nu[a][b] = nu[i][j];
    mu[a][b] = mu[i][j];
    sigma_p[a][b] = sigma_p[i][j];
    zeta[a][b] = zeta[i][j];
    const double ktr = icedem::tangential_stiffness_ratio(nu[i][j]);
    laws[a][b] = icedem::BlockCoeff{E[i][j], ktr, std::sqrt(ktr), mu[i][j], sigma_p[i][j], zeta[i][j], mu_roll, core};
  }
  // contact reaches at most the sum of the largest radii of the two types
  return maxrad[i] + maxrad[j];
}

// the critical step over all type pairs, as the LAMMPS adapter checks it (docs/pair_ice_contact.md):
// the smaller of the normal and tangential modes' contact_critical_step (core/timestep.h) for the
// stiffest k_n = E R*(largest radii) and the lightest atoms. Collective.
void PairIceContact::check_time_step()
{
  const int n = atom->ntypes;
  double worst = DBL_MAX;
  int wi = 0, wj = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (maxrad[i] <= 0.0 || maxrad[j] <= 0.0 || minmass[i] <= 0.0 || minmass[j] <= 0.0) continue;
      const double meff = icedem::effective_mass(minmass[i], minmass[j]);
      const double kn = E[i][j] * icedem::effective_radius(maxrad[i], maxrad[j]);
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
         "or use pair_style keyword 'dtcheck no'", STYLE, update->dt, worst, update->dt / worst, wi, wj,
         zeta[wi][wj]);
  dt_checked = update->dt;
}

void PairIceContact::compute(int eflag, int vflag)
{
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = vflag_fdotr = 0;
  if (dtcheck && update->dt != dt_checked) check_time_step();
  (this->*evalfn)();
}

// every listed pair that overlaps, computed from the lower-ID atom a's side (so every owner does
// the same arithmetic), the history written to both owners' copies; the law is core block_contact
template <bool FRICTION, bool PLASTIC, bool ROLLING, bool CORE> void PairIceContact::eval()
{
  constexpr bool HISTORY = FRICTION || PLASTIC;
  constexpr bool TORQUE = FRICTION || ROLLING;
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double **v = atom->v, **omega = atom->omega;
  if (update->setupflag) velocities->setup_velocities(v, omega);    // a continued run: the saved ones
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *tag = atom->tag, *type = atom->type;
  const int nlocal = atom->nlocal;
  const bool advance = !update->setupflag;
  const double dt = update->dt;
  const double depth_2d = domain->dimension == 2 ? thickness2d : 0.0;
  double counts[3] = {0.0, 0.0, 0.0};

  if (HISTORY) history->begin_step();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum || tag[i] == tag[j]) continue;
      const bool swap = tag[i] > tag[j];
      const int a = swap ? j : i, b = swap ? i : j;
      icedem::BlockPair p;
      const double r = std::sqrt(rsq);
      p.rinv = 1.0 / r;
      p.n = p.rinv * Vec3{x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      p.rsq = rsq;
      p.ra = radius[a];
      p.rb = radius[b];
      p.delta = p.ra + p.rb - r;
      p.depth_2d = depth_2d;
      p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], v[a][2] - v[b][2]};
      if (TORQUE) {
        p.wa = icedem::from_array(omega[a]);
        p.wb = icedem::from_array(omega[b]);
      }
      p.meff = icedem::effective_mass(rmass[a], rmass[b]);
      double *hi = HISTORY ? history->touch(i, tag[j]) : nullptr;
      double *hj = HISTORY && j < nlocal ? history->touch(j, tag[i]) : nullptr;
      icedem::BlockHistory h;
      if (HISTORY) {
        h.xi = Vec3{hi[H_XI0], hi[H_XI1], hi[H_XI2]};
        h.delta_p = hi[H_DELTA_P];
      }
      const icedem::BlockForces out =
          icedem::block_contact<FRICTION, PLASTIC, ROLLING, CORE>(laws[type[i]][type[j]], p, h, dt, advance);
      if (HISTORY && advance)
        for (double *hs : {hi, hj}) {
          if (!hs) continue;
          hs[H_XI0] = h.xi.x;
          hs[H_XI1] = h.xi.y;
          hs[H_XI2] = h.xi.z;
          hs[H_DELTA_P] = h.delta_p;
          hs[H_PLASTIC] = out.on_cap ? 1.0 : 0.0;
          hs[H_SLIDING] = out.sliding ? 1.0 : 0.0;
        }

      // force out.f and torque_a act on a; -out.f and torque_b on b
      const double sgn = swap ? -1.0 : 1.0;
      const Vec3 &ti = swap ? out.torque_b : out.torque_a;
      const Vec3 &tj = swap ? out.torque_a : out.torque_b;
      f[i][0] += sgn * out.f.x;
      f[i][1] += sgn * out.f.y;
      f[i][2] += sgn * out.f.z;
      if (TORQUE) icedem::add_to_array(torque[i], ti);
      if (j < nlocal) {
        f[j][0] -= sgn * out.f.x;
        f[j][1] -= sgn * out.f.y;
        f[j][2] -= sgn * out.f.z;
        if (TORQUE) icedem::add_to_array(torque[j], tj);
      }
      const double w = j < nlocal ? 1.0 : 0.5;
      counts[0] += w;
      if (PLASTIC && out.on_cap) counts[1] += w;
      if (FRICTION && out.sliding) counts[2] += w;
      // the force on a at the separation x_a - x_b: energy and virial, half for a ghost (newton off)
      if (evflag)
        ev_tally_xyz(i, j, nlocal, 0, out.energy, 0.0, out.f.x, out.f.y, out.f.z, x[a][0] - x[b][0],
                     x[a][1] - x[b][1], x[a][2] - x[b][2]);
    }
  }
  if (HISTORY) history->end_step();
  for (int k = 0; k < 3; k++) pvector[k] = counts[k];
}

void PairIceContact::write_restart_settings(FILE *fp)
{
  fwrite(&maxpartner, sizeof(int), 1, fp);
  fwrite(&dtcheck, sizeof(int), 1, fp);
  fwrite(&mu_roll, sizeof(double), 1, fp);
  fwrite(&thickness2d, sizeof(double), 1, fp);
  fwrite(&core, sizeof(double), 1, fp);
}

namespace {
void read_or_fail(LAMMPS *lmp, void *dst, size_t size, FILE *fp)
{
  if (fread(dst, size, 1, fp) != 1) fail_one(lmp, FLERR, "{}: the restart file ends early", STYLE);
}
}    // namespace

void PairIceContact::read_restart_settings(FILE *fp, const int, const int)
{
  if (comm->me == 0) {
    read_or_fail(lmp, &maxpartner, sizeof(int), fp);
    read_or_fail(lmp, &dtcheck, sizeof(int), fp);
    read_or_fail(lmp, &mu_roll, sizeof(double), fp);
    read_or_fail(lmp, &thickness2d, sizeof(double), fp);
    read_or_fail(lmp, &core, sizeof(double), fp);
  }
  MPI_Bcast(&maxpartner, 1, MPI_INT, 0, world);
  MPI_Bcast(&dtcheck, 1, MPI_INT, 0, world);
  MPI_Bcast(&mu_roll, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&thickness2d, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&core, 1, MPI_DOUBLE, 0, world);
}

void PairIceContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        double vals[5] = {E[i][j], nu[i][j], mu[i][j], sigma_p[i][j], zeta[i][j]};
        fwrite(vals, sizeof(double), 5, fp);
      }
    }
}

void PairIceContact::read_restart(FILE *fp, const int major, const int minor)
{
  read_restart_settings(fp, major, minor);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) read_or_fail(lmp, &setflag[i][j], sizeof(int), fp);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double vals[5];
      if (comm->me == 0) read_or_fail(lmp, vals, 5 * sizeof(double), fp);
      MPI_Bcast(vals, 5, MPI_DOUBLE, 0, world);
      E[i][j] = vals[0];
      nu[i][j] = vals[1];
      mu[i][j] = vals[2];
      sigma_p[i][j] = vals[3];
      zeta[i][j] = vals[4];
    }
}

double PairIceContact::memory_usage()
{
  const int n = atom->ntypes + 1;
  return static_cast<double>(n) * n * (5 * sizeof(double) + sizeof(icedem::BlockCoeff) + sizeof(int));
}
