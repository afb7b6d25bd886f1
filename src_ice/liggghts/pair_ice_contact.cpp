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

PairIceContact::PairIceContact(LAMMPS *lmp) :
    PairIceBase(lmp, "ice/contact", "ICE_CONTACT_HISTORY", H_NHIST, "sigma_p", "plastic limit sigma_p")
{
}

PairIceContact::~PairIceContact()
{
  memory->destroy(laws);
}

void PairIceContact::allocate()
{
  PairIceBase::allocate();
  const int n = atom->ntypes + 1;
  memory->create(laws, n, n, "pair:laws");
}

void PairIceContact::settings(int narg, char **arg)
{
  int iarg = 0;
  auto need = [&](const char *key) {
    if (iarg + 1 >= narg) fail(lmp, FLERR, "{}: keyword '{}' needs 1 value(s)", STYLE, key);
  };
  while (iarg < narg) {
    if (const int used = parse_common_keyword(narg, arg, iarg)) {
      iarg += used;
      continue;
    }
    const std::string key = arg[iarg];
    need(arg[iarg]);
    if (key == "rolling") {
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

void PairIceContact::init_style()
{
  check_common(0);
  const int n = atom->ntypes;
  int friction = 0, plastic = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (mu[i][j] > 0.0) friction = 1;
      if (strength[i][j] > 0.0) plastic = 1;
    }
  if (friction || plastic) history->init(maxpartner);
  // the code path is chosen here, once: disabled features cost nothing per pair
  const int features = friction * 8 + plastic * 4 + (mu_roll > 0.0 ? 2 : 0) + (plastic && core > 0.0 ? 1 : 0);
  evalfn = pick(features, std::make_integer_sequence<int, 16>{});
}

template <int... B>
PairIceContact::EvalFn PairIceContact::pick(int f, std::integer_sequence<int, B...>)
{
  static constexpr EvalFn table[] = {&PairIceContact::eval<(B & 8) != 0, (B & 4) != 0, (B & 2) != 0, (B & 1) != 0>...};
  return table[f];
}

// the core law's coefficients of type pair (i, j)
void PairIceContact::set_law(int i, int j)
{
  const double ktr = icedem::tangential_stiffness_ratio(nu[i][j]);
  laws[i][j] = icedem::BlockCoeff{E[i][j], ktr, std::sqrt(ktr), mu[i][j], strength[i][j], zeta[i][j], mu_roll, core};
}

// k_n / E = R* <= R* of the two types' largest radii
double PairIceContact::stiffness_bound(int i, int j)
{
  if (maxrad[i] <= 0.0 || maxrad[j] <= 0.0) return 0.0;
  return icedem::effective_radius(maxrad[i], maxrad[j]);
}

void PairIceContact::compute(int eflag, int vflag)
{
  begin_compute(eflag, vflag);
  (this->*evalfn)();
}

// every listed pair that overlaps, computed from the lower-ID atom a's side (so every owner does
// the same arithmetic), the history written to both owners' copies; the law is core block_contact
template <bool FRICTION, bool PLASTIC, bool ROLLING, bool CORE> void PairIceContact::eval()
{
  constexpr bool HISTORY = FRICTION || PLASTIC;
  constexpr bool TORQUE = FRICTION || ROLLING;
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double **v = vel, **omega = omg;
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
        h.sliding = hi[H_SLIDING] != 0.0;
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
  fwrite(&mu_roll, sizeof(double), 1, fp);
  fwrite(&thickness2d, sizeof(double), 1, fp);
  fwrite(&core, sizeof(double), 1, fp);
}

void PairIceContact::read_restart_settings(FILE *fp, const int, const int)
{
  if (comm->me == 0) {
    read_or_fail(&mu_roll, sizeof(double), fp);
    read_or_fail(&thickness2d, sizeof(double), fp);
    read_or_fail(&core, sizeof(double), fp);
  }
  MPI_Bcast(&mu_roll, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&thickness2d, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&core, 1, MPI_DOUBLE, 0, world);
}
