/* ----------------------------------------------------------------------
   IceDEM: pair_style ice/floe, see pair_ice_floe.h and docs/pair_ice_floe.md
------------------------------------------------------------------------- */

#include "pair_ice_floe.h"

#include "contact_history.h"
#include "ice_cite.h"
#include "ice_param.h"
#include "core/contact.h"
#include "core/floe.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;
using icedem::Vec3;

PairIceFloe::PairIceFloe(LAMMPS *lmp) : PairIceContact(lmp, "ice/floe")
{
  IceCite::add(lmp, IceCite::FLOE_CONTACT);
  strength_label = "fracture toughness K_Ic";
  strength_symbol = "K_Ic";
  delete history;
  history = new ContactHistory(lmp, style_name, "ICE_FLOE_HISTORY", F_NHIST);
  overlap_exempt_column = 4;    // single()'s failed flag: failed contacts overlap by design
}

PairIceFloe::~PairIceFloe()
{
  delete[] maxthick;
  memory->destroy(ridge_area);
}

void PairIceFloe::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const int used = parse_common_keyword(narg, arg, iarg);
    if (used) {
      iarg += used;
      continue;
    }
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Pair style ice/floe: keyword '{}' needs a value", key);
    if (key == "rho_w" || key == "rho_i" || key == "g") {
      const double val = IceInput::number(lmp, "Pair style ice/floe", key, arg[iarg + 1]);
      if (!(val > 0.0)) error->all(FLERR, "Pair style ice/floe: {} must be > 0, got {}", key, val);
      (key == "rho_w" ? rho_w : key == "rho_i" ? rho_i : gravity) = val;
    } else if (key == "ridging") {
      ridging = IceInput::logical(lmp, "Pair style ice/floe", "keyword ridging", arg[iarg + 1]);
    } else if (key == "heal") {
      heal_tau = IceInput::number(lmp, "Pair style ice/floe", "heal time tau", arg[iarg + 1]);
      if (heal_tau < 0.0)
        error->all(FLERR, "Pair style ice/floe: heal time tau must be >= 0 (0 = no healing), got {}",
                   heal_tau);
    } else {
      error->all(FLERR,
                 "Pair style ice/floe: unknown keyword '{}' (expected rho_w, rho_i, g, ridging, heal, "
                 "maxpartner or dtcheck)",
                 key);
    }
    iarg += 2;
  }
  if (rho_w <= 0.0 || rho_i <= 0.0 || gravity <= 0.0)
    error->all(FLERR,
               "Pair style ice/floe needs the hydrostatic parameters of the post-failure slip "
               "surface: 'pair_style ice/floe rho_w <water density> rho_i <ice density> g "
               "<gravity>'");
  if (rho_i >= rho_w)
    error->all(FLERR, "Pair style ice/floe: ice density rho_i = {} must be below the water density rho_w = {}",
               rho_i, rho_w);
}

void PairIceFloe::init_style()
{
  check_common(2);

  int flag = 0, cols = 0, ghost = 0;
  thickness_index = atom->find_custom_ghost("thickness", flag, cols, ghost);
  if (thickness_index < 0 || flag != 1 || cols != 0)
    error->all(FLERR,
               "Pair style ice/floe needs the per-atom floe thickness: define it with 'fix ID all "
               "property/atom d_thickness ghost yes' and set it (e.g. 'set type 1 d_thickness 1.0')");
  comm_each_step = (ridging || !ghost) ? 1 : 0;

  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i + 1; j <= n; j++)
      if (!setflag[i][j]) mix(i, j);

  double *th = atom->dvector[thickness_index];
  delete[] maxthick;
  maxthick = new double[n + 1];
  auto *loc = new double[n + 1];
  for (int t = 0; t <= n; t++) loc[t] = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(th[i] > 0.0))
      error->one(FLERR, "Pair style ice/floe: atom {} has thickness {}; every floe needs d_thickness > 0",
                 atom->tag[i], th[i]);
    loc[atom->type[i]] = std::max(loc[atom->type[i]], th[i]);
  }
  MPI_Allreduce(loc, maxthick, n + 1, MPI_DOUBLE, MPI_MAX, world);
  delete[] loc;

  int friction = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++)
      if (mu[i][j] > 0.0) friction = 1;
  history_active = 1;
  history->init(maxpartner, instance_suffix());
  if (ridging) check_ridging_integrator();

  const int heal = heal_tau > 0.0 ? 1 : 0;
  static const FloeEvalFn table[16] = {
      &PairIceFloe::eval_floe<0, 0, 0, 0>, &PairIceFloe::eval_floe<0, 0, 0, 1>,
      &PairIceFloe::eval_floe<0, 0, 1, 0>, &PairIceFloe::eval_floe<0, 0, 1, 1>,
      &PairIceFloe::eval_floe<0, 1, 0, 0>, &PairIceFloe::eval_floe<0, 1, 0, 1>,
      &PairIceFloe::eval_floe<0, 1, 1, 0>, &PairIceFloe::eval_floe<0, 1, 1, 1>,
      &PairIceFloe::eval_floe<1, 0, 0, 0>, &PairIceFloe::eval_floe<1, 0, 0, 1>,
      &PairIceFloe::eval_floe<1, 0, 1, 0>, &PairIceFloe::eval_floe<1, 0, 1, 1>,
      &PairIceFloe::eval_floe<1, 1, 0, 0>, &PairIceFloe::eval_floe<1, 1, 0, 1>,
      &PairIceFloe::eval_floe<1, 1, 1, 0>, &PairIceFloe::eval_floe<1, 1, 1, 1>};
  floe_evalfn = table[friction * 8 + ridging * 4 + heal * 2 + bonds_active];
}

// ridging changes the floes' radii, so their moment of inertia must follow the current radius as a
// disc's: fix nve/sphere with its disc keyword (the keyword itself is not visible to a plugin through
// the public LAMMPS headers; docs/pair_ice_floe.md asks for it)
void PairIceFloe::check_ridging_integrator()
{
  if (modify->get_fix_by_style("^nve/sphere").empty())
    error->all(FLERR, "Pair style ice/floe: keyword ridging yes changes the floes' radii and needs 'fix ID group "
               "nve/sphere disc' (it integrates rotation with the disc inertia of the current radius); no fix "
               "nve/sphere is defined");
}

// k_n / E = min(h_i, h_j) <= min of the two types' thickest floes
double PairIceFloe::stiffness_bound(int i, int j)
{
  if (!maxthick) return 0.0;
  return std::min(maxthick[i], maxthick[j]);
}

// An intact contact carries less than K_Ic h^(3/2) with k_n = E h, h = min(h_i, h_j), so it
// overlaps by less than K_Ic sqrt(h) / E; the bound is twice that over the smallest radius of the
// two types (at most the geometric bound; the bound alone where K_Ic = 0). With healing, a healed contact keeps the overlap it
// failed at as its offset, so no bound is promised (0). Collective: reduces the radii.
void PairIceFloe::fill_overlap_bound()
{
  PairIceContact::fill_overlap_bound();
  const int n = atom->ntypes;
  auto *loc = new double[n + 1];
  auto *rmin = new double[n + 1];
  for (int t = 0; t <= n; t++) loc[t] = -DBL_MAX;
  for (int i = 0; i < atom->nlocal; i++) loc[atom->type[i]] = std::max(loc[atom->type[i]], -atom->radius[i]);
  MPI_Allreduce(loc, rmin, n + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++) {
      double &b = overlap_bound[i][j];
      b = GEOMETRIC_OVERLAP_BOUND;
      const int lo = std::min(i, j), hi = std::max(i, j);    // coefficients are kept for i <= j
      const double r = std::min(-rmin[i], -rmin[j]);
      const double h = maxthick ? std::min(maxthick[i], maxthick[j]) : 0.0;
      if (heal_tau > 0.0) b = 0.0;
      else if (strength[lo][hi] > 0.0 && E[lo][hi] > 0.0 && r > 0.0 && h > 0.0)
        b = std::min(b, 2.0 * strength[lo][hi] * std::sqrt(h) / (E[lo][hi] * r));
    }
  delete[] loc;
  delete[] rmin;
}

int PairIceFloe::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  if (comm_mode == COMM_VELOCITIES) return PairIceContact::pack_forward_comm(n, list, buf, pbc_flag, pbc);
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = thickness[list[k]];
    if (ridging) buf[m++] = atom->radius[list[k]];
  }
  return m;
}

void PairIceFloe::unpack_forward_comm(int n, int first, double *buf)
{
  if (comm_mode == COMM_VELOCITIES) {
    PairIceContact::unpack_forward_comm(n, first, buf);
    return;
  }
  int m = 0;
  for (int i = first; i < first + n; i++) {
    thickness[i] = buf[m++];
    if (ridging) atom->radius[i] = buf[m++];
  }
}

void PairIceFloe::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  watch_time_step();
  thickness = atom->dvector[thickness_index];
  if (ridging && !update->setupflag) {
    double *radius = atom->radius;
    for (int i = 0; i < atom->nlocal; i++) {
      double &pending = history->state(i, ContactHistory::PENDING_AREA);
      if (pending > 0.0) {
        if (!icedem::ridge_floe(pending, radius[i], thickness[i]))
          error->one(FLERR, "Pair style ice/floe: ridging would shrink floe {} to zero area", atom->tag[i]);
        pending = 0.0;
      }
    }
  }
  if (comm_each_step) {
    comm_mode = COMM_FLOE;
    comm->forward_comm(this, ridging ? 2 : 1);
  }
  prepare_velocities();
  if (ridging && atom->nmax > nmax_ridge) {
    nmax_ridge = atom->nmax;
    memory->destroy(ridge_area);
    memory->create(ridge_area, nmax_ridge, "pair:ridge_area");
  }
  (this->*floe_evalfn)();
}

template <int FRICTION, int RIDGE, int HEAL, int BONDS> void PairIceFloe::eval_floe()
{
  double **x = atom->x, **v = vel, **f = atom->f;
  double **omega = omg, **torque = atom->torque;
  double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const double *th = thickness;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int *num_bond = atom->num_bond;
  int *const *bond_type = atom->bond_type;
  tagint *const *bond_atom = atom->bond_atom;
  const bool update_history = !update->setupflag;
  const double dt = update->dt;
  const double tau = heal_tau;
  const double *special_lj = force->special_lj;
  const int skip = skip_bonded;
  double *dA = ridge_area;
  if (RIDGE)
    for (int i = 0; i < nlocal; i++) dA[i] = 0.0;

  double ncontact = 0.0, nfailed = 0.0, nsliding = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  history->begin_step(list);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const int itype = type[i];
    short *hint = history->hints(ii);
    for (int jj = 0; jj < jnum; jj++) {    // start loading the rows of i's current partners
      const int j = jlist[jj] & NEIGHMASK;
      if (j < nlocal && hint[2 * jj + 1] >= 0) history->prefetch(j, hint[2 * jj + 1]);
    }
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx0 = x[i][0] - x[j][0], dy0 = x[i][1] - x[j][1];
      const double rsq = dx0 * dx0 + dy0 * dy0;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) {
        history->release(i, tag[j], hint[2 * jj]);
        if (j < nlocal) history->release(j, tag[i], hint[2 * jj + 1]);
        continue;
      }
      if (BONDS) {
        const int sb = (jlist[jj] >> SBBITS) & 3;
        if (sb && special_lj[sb] == 0.0) continue;
        if (skip && bonded(i, j, num_bond, bond_type, bond_atom, tag)) continue;
      }
      if (tag[i] == tag[j]) continue;
      if (j < nlocal) history->prefetch(j, hint[2 * jj + 1]);

      // compute from the lower-tag floe's side, so every owner does the same arithmetic
      const bool swap = tag[i] > tag[j];
      const int a = swap ? j : i, b = swap ? i : j;
      const Coeff &c = coeffs[itype][type[j]];
      const Vec3 d{x[a][0] - x[b][0], x[a][1] - x[b][1], 0.0};
      const double r = std::sqrt(rsq);
      const Vec3 nrm = (1.0 / r) * d;
      const double ra = radius[a], rb = radius[b];
      const double delta = radsum - r;
      const Vec3 dv{v[a][0] - v[b][0], v[a][1] - v[b][1], 0.0};
      const double vn = icedem::dot(dv, nrm);
      const double meff = icedem::effective_mass(rmass[a], rmass[b]);
      const double kn = icedem::floe_normal_stiffness(c.E, th[a], th[b]);
      const double fdamp = -icedem::dashpot(c.zeta, kn, meff) * vn;

      double *hi = history->touch(i, tag[j], hint[2 * jj]);
      double *hj = j < nlocal ? history->touch(j, tag[i], hint[2 * jj + 1]) : nullptr;

      int failed = hi[F_FAILED] != 0.0;
      double delta_p = hi[F_DELTA_P];
      double area_prev = hi[F_AREA];
      double tfail = hi[F_TFAIL];
      const double ffail = c.strength > 0.0 ? icedem::floe_failure_force(c.strength, th[a], th[b]) : DBL_MAX;

      Vec3 xi;
      Vec3 vt;
      double kt = 0.0, gt = 0.0;
      if (FRICTION) {
        const Vec3 wa{0.0, 0.0, omega[a][2]}, wb{0.0, 0.0, omega[b][2]};
        vt = icedem::tangential_velocity(dv, wa, wb, ra, rb, nrm);
        xi = Vec3{hi[F_XI0], hi[F_XI1], 0.0};
        if (update_history) xi = icedem::rotate_spring(xi, nrm) + dt * vt;
        kt = c.ktr * kn;
        gt = icedem::dashpot(c.zeta, kt, meff);
      }

      double fn = 0.0, fe = 0.0;
      bool sliding = false;
      Vec3 ft;
      double area = 0.0;
      if (!failed) {
        fe = std::max(0.0, kn * (delta - delta_p));
        fn = fe + fdamp;
        if (FRICTION) {
          Vec3 xi_trial = xi;
          bool sl = false;
          const Vec3 ft_trial = icedem::coulomb_friction(xi_trial, vt, kt, gt, c.mu, fn, sl);
          const Vec3 ftot = fn * nrm + ft_trial;
          if (icedem::dot(ftot, ftot) >= ffail * ffail) {
            failed = 1;
          } else {
            xi = xi_trial;
            ft = ft_trial;
            sliding = sl;
          }
        } else if (std::fabs(fn) >= ffail) {
          failed = 1;
        }
        if (failed) {
          // compressive failure: from this step on the contact is a slip surface
          area = icedem::disc_overlap_area(ra, rb, r);
          area_prev = area;
          tfail = 0.0;
        }
      }
      if (failed) {
        if (!RIDGE || area == 0.0) area = icedem::disc_overlap_area(ra, rb, r);
        const double fslip = icedem::floe_slip_stress(rho_w, rho_i, gravity, th[a], th[b]) * area;
        double fcap = fslip;
        double phi = 0.0;
        if (HEAL) {
          phi = icedem::heal_fraction(tfail, tau);
          fcap = icedem::floe_post_failure_cap(phi, fslip, ffail);
        }
        bool on_cap;
        fe = icedem::plastic_normal(kn, delta, fcap, delta_p, on_cap);
        fn = icedem::capped_normal(fe, fdamp, fcap);
        if (FRICTION) ft = icedem::coulomb_friction(xi, vt, kt, gt, c.mu, fn, sliding);
        if (RIDGE) {
          const double grow = area - area_prev;
          if (update_history && grow > 0.0) {
            dA[i] += 0.5 * grow;
            if (j < nlocal) dA[j] += 0.5 * grow;
          }
          area_prev = area;
        }
        if (HEAL && update_history) {
          tfail += dt;
          if (phi >= 1.0) failed = 0;    // healed: intact again, elastic from the current offset
        }
      }

      if (update_history) {
        for (double *h : {hi, hj}) {
          if (!h) continue;
          if (FRICTION) {
            h[F_XI0] = xi.x;
            h[F_XI1] = xi.y;
          }
          h[F_DELTA_P] = delta_p;
          h[F_FAILED] = failed;
          h[F_SLIDING] = sliding ? 1.0 : 0.0;
          h[F_AREA] = area_prev;
          h[F_TFAIL] = tfail;
        }
      }

      const Vec3 fvec = fn * nrm + ft;
      const double tz_a = FRICTION ? -ra * (nrm.x * ft.y - nrm.y * ft.x) : 0.0;
      const double tz_b = FRICTION ? -rb * (nrm.x * ft.y - nrm.y * ft.x) : 0.0;
      const double sgn = swap ? -1.0 : 1.0;
      f[i][0] += sgn * fvec.x;
      f[i][1] += sgn * fvec.y;
      if (FRICTION) torque[i][2] += swap ? tz_b : tz_a;
      const double w = j < nlocal ? 1.0 : 0.5;
      if (j < nlocal) {
        f[j][0] -= sgn * fvec.x;
        f[j][1] -= sgn * fvec.y;
        if (FRICTION) torque[j][2] += swap ? tz_a : tz_b;
      }
      ncontact += w;
      if (failed) nfailed += w;
      if (sliding) nsliding += w;

      if (evflag) {
        const double energy = 0.5 * fe * fe / kn + (FRICTION ? 0.5 * kt * icedem::dot(xi, xi) : 0.0);
        ev_tally_xyz(i, j, nlocal, 0, energy, 0.0, fvec.x, fvec.y, 0.0, d.x, d.y, 0.0);
      }
    }
  }
  history->end_step(update_history);

  // volume-conserving ridging: the plan area each owned floe lost this step is applied at the
  // start of the next step (so that this step's forces, and a restart's setup, see one geometry)
  if (RIDGE && update_history)
    for (int i = 0; i < nlocal; i++)
      if (dA[i] > 0.0) history->state(i, ContactHistory::PENDING_AREA) += dA[i];
  pvector[0] = ncontact;
  pvector[1] = nfailed;
  pvector[2] = nsliding;
}

/* ---------------------------------------------------------------------- */

// normal force / r as fforce; svector: fn, |ft|, overlap, plastic offset, failed, sliding
double PairIceFloe::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                           double /*factor_lj*/, double &fforce)
{
  if (!single_in_contact(i, j, rsq, fforce)) return 0.0;
  const double ri = atom->radius[i], rj = atom->radius[j];
  const double *th = atom->dvector[thickness_index];
  const Coeff &c = coeffs[itype][jtype];
  const double r = std::sqrt(rsq);
  const double delta = ri + rj - r;
  const double kn = icedem::floe_normal_stiffness(c.E, th[i], th[j]);
  const double *h = history->find(i, atom->tag[j]);
  double **x = atom->x, **v = atom->v;
  const Vec3 nrm = (1.0 / r) * Vec3{x[i][0] - x[j][0], x[i][1] - x[j][1], 0.0};
  const Vec3 dv{v[i][0] - v[j][0], v[i][1] - v[j][1], 0.0};
  const double meff = icedem::effective_mass(atom->rmass[i], atom->rmass[j]);
  const double fdamp = -icedem::dashpot(c.zeta, kn, meff) * icedem::dot(dv, nrm);
  const double delta_p = h ? h[F_DELTA_P] : 0.0;
  double fe = std::max(0.0, kn * (delta - delta_p));
  double fn = fe + fdamp;
  if (h && h[F_FAILED] != 0.0) {
    double fcap = icedem::floe_slip_stress(rho_w, rho_i, gravity, th[i], th[j]) *
        icedem::disc_overlap_area(ri, rj, r);
    if (heal_tau > 0.0)
      fcap = icedem::floe_post_failure_cap(icedem::heal_fraction(h[F_TFAIL], heal_tau), fcap,
                                           icedem::floe_failure_force(c.strength, th[i], th[j]));
    fe = std::min(fe, fcap);
    fn = icedem::capped_normal(fe, fdamp, fcap);
  }
  fforce = fn / r;
  svector[0] = fn;
  svector[2] = delta;
  double energy = 0.5 * fe * fe / kn;
  if (h) {
    const double kt = c.ktr * kn;
    const double xi2 = h[F_XI0] * h[F_XI0] + h[F_XI1] * h[F_XI1];
    svector[1] = std::min(kt * std::sqrt(xi2), c.mu * std::fabs(fn));
    svector[3] = delta_p;
    svector[4] = h[F_FAILED];
    svector[5] = h[F_SLIDING];
    energy += 0.5 * kt * xi2;
  }
  return energy;
}

void PairIceFloe::write_restart_settings(FILE *fp)
{
  fwrite(&maxpartner, sizeof(int), 1, fp);
  fwrite(&dtcheck, sizeof(int), 1, fp);
  fwrite(&ridging, sizeof(int), 1, fp);
  const double vals[4] = {rho_w, rho_i, gravity, heal_tau};
  fwrite(vals, sizeof(double), 4, fp);
}

void PairIceFloe::read_restart_settings(FILE *fp)
{
  int ivals[3];
  double vals[4];
  if (comm->me == 0) {
    utils::sfread(FLERR, ivals, sizeof(int), 3, fp, nullptr, error);
    utils::sfread(FLERR, vals, sizeof(double), 4, fp, nullptr, error);
  }
  MPI_Bcast(ivals, 3, MPI_INT, 0, world);
  MPI_Bcast(vals, 4, MPI_DOUBLE, 0, world);
  maxpartner = ivals[0];
  dtcheck = ivals[1];
  ridging = ivals[2];
  rho_w = vals[0];
  rho_i = vals[1];
  gravity = vals[2];
  heal_tau = vals[3];
}

double PairIceFloe::memory_usage()
{
  return PairIceContact::memory_usage() + static_cast<double>(nmax_ridge) * sizeof(double);
}
