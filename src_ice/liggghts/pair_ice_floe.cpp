/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: pair_style ice/floe, see pair_ice_floe.h
------------------------------------------------------------------------- */

#include "pair_ice_floe.h"

#include "contact_history.h"
#include "ice_compat.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include "core/contact.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;
using namespace icedem_liggghts;
using icedem::Vec3;

static const char *const STYLE = "Pair style ice/floe";

PairIceFloe::PairIceFloe(LAMMPS *lmp) :
    PairIceBase(lmp, "ice/floe", "ICE_FLOE_HISTORY", F_NHIST, "K_Ic", "fracture toughness K_Ic")
{
  comm_forward = 1;    // the thickness
}

PairIceFloe::~PairIceFloe()
{
  delete[] maxthick;
  memory->destroy(laws);
}

void PairIceFloe::allocate()
{
  PairIceBase::allocate();
  const int n = atom->ntypes + 1;
  memory->create(laws, n, n, "pair:laws");
}

void PairIceFloe::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (const int used = parse_common_keyword(narg, arg, iarg)) {
      iarg += used;
      continue;
    }
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) fail(lmp, FLERR, "{}: keyword '{}' needs a value", STYLE, key);
    if (key == "rho_w" || key == "rho_i" || key == "g") {
      const double val = number(lmp, STYLE, key, arg[iarg + 1]);
      if (!(val > 0.0)) fail(lmp, FLERR, "{}: {} must be > 0, got {}", STYLE, key, val);
      (key == "rho_w" ? rho_w : key == "rho_i" ? rho_i : gravity) = val;
    } else if (key == "ridging") {
      if (logical(lmp, STYLE, "keyword ridging", arg[iarg + 1]))
        fail(lmp, FLERR, "{}: ridging yes is not available in LIGGGHTS yet: the radius changes it makes, and their "
             "communication to the ghosts, are not ported (docs/liggghts.md)", STYLE);
    } else if (key == "heal") {
      heal_tau = number(lmp, STYLE, "heal time tau", arg[iarg + 1]);
      if (heal_tau < 0.0)
        fail(lmp, FLERR, "{}: heal time tau must be >= 0 (0 = no healing), got {}", STYLE, heal_tau);
    } else {
      fail(lmp, FLERR, "{}: unknown keyword '{}' (expected rho_w, rho_i, g, ridging, heal, maxpartner or dtcheck)",
           STYLE, key);
    }
    iarg += 2;
  }
  if (rho_w <= 0.0 || rho_i <= 0.0 || gravity <= 0.0)
    fail(lmp, FLERR, "{} needs the hydrostatic parameters of the post-failure slip surface: 'pair_style ice/floe "
         "rho_w <water density> rho_i <ice density> g <gravity>'", STYLE);
  if (rho_i >= rho_w)
    fail(lmp, FLERR, "{}: ice density rho_i = {} must be below the water density rho_w = {}", STYLE, rho_i, rho_w);
}

void PairIceFloe::init_style()
{
  check_common(2);
  thickness_fix = modify->find_fix_property("thickness", "property/atom", "scalar", 0, 0, STYLE, false);
  if (!thickness_fix)
    fail(lmp, FLERR, "{} needs the per-atom floe thickness: define it with 'fix ID all property/atom thickness "
         "scalar yes yes no H' (and set it per atom with 'set ... property/atom thickness H')", STYLE);
  thickness = thickness_fix->vector_atom;

  const int n = atom->ntypes;
  delete[] maxthick;
  maxthick = new double[n + 1];
  std::vector<double> loc(n + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(thickness[i] > 0.0))
      fail_one(lmp, FLERR, "{}: atom {} has thickness {}; every floe needs a thickness > 0", STYLE, atom->tag[i],
               thickness[i]);
    loc[atom->type[i]] = std::max(loc[atom->type[i]], thickness[i]);
  }
  MPI_Allreduce(loc.data(), maxthick, n + 1, MPI_DOUBLE, MPI_MAX, world);

  int friction = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++)
      if (mu[i][j] > 0.0) friction = 1;
  history->init(maxpartner);
  const bool heal = heal_tau > 0.0;
  evalfn = friction ? (heal ? &PairIceFloe::eval<true, true> : &PairIceFloe::eval<true, false>)
                    : (heal ? &PairIceFloe::eval<false, true> : &PairIceFloe::eval<false, false>);
}

void PairIceFloe::set_law(int i, int j)
{
  laws[i][j] = icedem::FloeCoeff{E[i][j], icedem::tangential_stiffness_ratio(nu[i][j]), mu[i][j], strength[i][j],
                                 zeta[i][j], rho_w, rho_i, gravity, heal_tau};
}

// k_n / E = min(h_i, h_j) <= min of the two types' thickest floes
double PairIceFloe::stiffness_bound(int i, int j)
{
  if (!maxthick) return 0.0;
  return std::min(maxthick[i], maxthick[j]);
}

int PairIceFloe::pack_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; k++) buf[k] = thickness[list[k]];
  return comm_forward;    // LIGGGHTS's pack_comm returns the count per atom (ice_compat.h)
}

void PairIceFloe::unpack_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) thickness[first + k] = buf[k];
}

void PairIceFloe::compute(int eflag, int vflag)
{
  begin_compute(eflag, vflag);
  thickness = thickness_fix->vector_atom;    // the fix may have grown its array
  comm->forward_comm_pair(this);             // ghosts' thickness, whatever the fix's ghost setting
  (this->*evalfn)();
}

// every listed pair that overlaps, in plan view (x, y and the spin about z), computed from the
// lower-ID floe a's side, the history written to both owners' copies; the law is core floe_contact
template <bool FRICTION, bool HEAL> void PairIceFloe::eval()
{
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double **v = vel, **omega = omg;
  const double *radius = atom->radius, *rmass = atom->rmass, *th = thickness;
  const int *tag = atom->tag, *type = atom->type;
  const int nlocal = atom->nlocal;
  const bool advance = !update->setupflag;
  const double dt = update->dt;
  double counts[3] = {0.0, 0.0, 0.0};

  history->begin_step();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
      const double rsq = dx * dx + dy * dy;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum || tag[i] == tag[j]) continue;
      const bool swap = tag[i] > tag[j];
      const int a = swap ? j : i, b = swap ? i : j;
      const Vec3 d{x[a][0] - x[b][0], x[a][1] - x[b][1], 0.0};
      icedem::FloePair p;
      p.r = std::sqrt(rsq);
      p.n = (1.0 / p.r) * d;
      p.ra = radius[a];
      p.rb = radius[b];
      p.delta = p.ra + p.rb - p.r;
      p.ha = th[a];
      p.hb = th[b];
      p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], 0.0};
      if (FRICTION) {
        p.wa = omega[a][2];
        p.wb = omega[b][2];
      }
      p.meff = icedem::effective_mass(rmass[a], rmass[b]);
      double *hi = history->touch(i, tag[j]);
      double *hj = j < nlocal ? history->touch(j, tag[i]) : nullptr;
      icedem::FloeHistory h{Vec3{hi[F_XI0], hi[F_XI1], 0.0}, hi[F_DELTA_P], hi[F_FAILED] != 0.0, hi[F_AREA],
                            hi[F_TFAIL], hi[F_SLIDING] != 0.0};
      const icedem::FloeForces out =
          icedem::floe_contact<FRICTION, false, HEAL>(laws[type[i]][type[j]], p, h, dt, advance);
      if (advance)
        for (double *hs : {hi, hj}) {
          if (!hs) continue;
          if (FRICTION) {
            hs[F_XI0] = h.xi.x;
            hs[F_XI1] = h.xi.y;
          }
          hs[F_DELTA_P] = h.delta_p;
          hs[F_FAILED] = h.failed;
          hs[F_SLIDING] = out.sliding ? 1.0 : 0.0;
          hs[F_AREA] = h.area;
          hs[F_TFAIL] = h.tfail;
        }

      // force out.f and torque tz_a act on a; -out.f and tz_b on b
      const double sgn = swap ? -1.0 : 1.0;
      f[i][0] += sgn * out.f.x;
      f[i][1] += sgn * out.f.y;
      if (FRICTION) torque[i][2] += swap ? out.tz_b : out.tz_a;
      if (j < nlocal) {
        f[j][0] -= sgn * out.f.x;
        f[j][1] -= sgn * out.f.y;
        if (FRICTION) torque[j][2] += swap ? out.tz_a : out.tz_b;
      }
      const double w = j < nlocal ? 1.0 : 0.5;
      counts[0] += w;
      if (out.failed) counts[1] += w;
      if (FRICTION && out.sliding) counts[2] += w;
      if (evflag) ev_tally_xyz(i, j, nlocal, 0, out.energy, 0.0, out.f.x, out.f.y, out.f.z, d.x, d.y, d.z);
    }
  }
  history->end_step();
  for (int k = 0; k < 3; k++) pvector[k] = counts[k];
}

void PairIceFloe::write_restart_settings(FILE *fp)
{
  const double vals[4] = {rho_w, rho_i, gravity, heal_tau};
  fwrite(vals, sizeof(double), 4, fp);
}

void PairIceFloe::read_restart_settings(FILE *fp, const int, const int)
{
  double vals[4];
  if (comm->me == 0) read_or_fail(vals, 4 * sizeof(double), fp);
  MPI_Bcast(vals, 4, MPI_DOUBLE, 0, world);
  rho_w = vals[0];
  rho_i = vals[1];
  gravity = vals[2];
  heal_tau = vals[3];
}
