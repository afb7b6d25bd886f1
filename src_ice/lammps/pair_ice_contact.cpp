/* ----------------------------------------------------------------------
   IceDEM: pair_style ice/contact, see pair_ice_contact.h and
   docs/pair_ice_contact.md
------------------------------------------------------------------------- */

#include "pair_ice_contact.h"

#include "contact_history.h"
#include "ice_cite.h"
#include "ice_dispatch.h"
#include "ice_param.h"
#include "core/block_contact.h"
#include "core/contact.h"
#include "core/timestep.h"
#include "fix_ice_velocities.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace LAMMPS_NS;
using icedem::Vec3;

PairIceContact::PairIceContact(LAMMPS *lmp) : PairIceContact(lmp, "ice/contact")
{
  IceCite::add(lmp, IceCite::BLOCK_CONTACT);
}

PairIceContact::PairIceContact(LAMMPS *lmp, const char *style) : Pair(lmp), style_name(style)
{
  IceInput::require_si_units(lmp, "Pair style " + style_name);
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  finitecutflag = 1;
  no_virial_fdotr_compute = 1;
  nextra = 3;    // contacts, plastic contacts, sliding contacts
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  single_extra = 6;    // fn, |ft|, overlap, plastic offset, plastic flag, sliding flag
  svector = new double[single_extra];
  history = new ContactHistory(lmp, style_name, "ICE_CONTACT_HISTORY", H_NHIST);
}

PairIceContact::~PairIceContact()
{
  delete[] pvector;
  delete[] svector;
  delete history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(mu);
    memory->destroy(strength);
    memory->destroy(zeta);
    memory->destroy(coeffs);
    delete[] maxrad;
    delete[] minmass;
  }
  memory->destroy(overlap_bound);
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
  memory->create(strength, n, n, "pair:strength");
  memory->create(zeta, n, n, "pair:zeta");
  memory->create(coeffs, n, n, "pair:coeffs");
  maxrad = new double[n];
  minmass = new double[n];
  for (int i = 0; i < n; i++) maxrad[i] = minmass[i] = 0.0;
}

/* ---------------------------------------------------------------------- */

int PairIceContact::parse_common_keyword(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  const std::string style = "Pair style " + style_name;
  auto need = [&](int nval) {
    if (iarg + nval >= narg)
      error->all(FLERR, "Pair style {}: keyword '{}' needs {} value(s)", style_name, key, nval);
  };
  if (key == "maxpartner") {
    need(1);
    maxpartner = IceInput::integer(lmp, style, "keyword maxpartner", arg[iarg + 1]);
    if (maxpartner < 1 || maxpartner > 1000)
      error->all(FLERR, "Pair style {}: maxpartner must be in [1, 1000], got {}", style_name, maxpartner);
    return 2;
  }
  if (key == "dtcheck") {
    need(1);
    dtcheck = IceInput::logical(lmp, style, "keyword dtcheck", arg[iarg + 1]);
    return 2;
  }
  return 0;
}

void PairIceContact::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    int used = parse_common_keyword(narg, arg, iarg);
    if (used) {
      iarg += used;
      continue;
    }
    const std::string key = arg[iarg];
    if (key == "rolling") {
      if (iarg + 1 >= narg) error->all(FLERR, "Pair style ice/contact: keyword 'rolling' needs a value mu_r");
      mu_roll = IceInput::number(lmp, "Pair style ice/contact", "rolling friction mu_r", arg[iarg + 1]);
      if (mu_roll < 0.0)
        error->all(FLERR, "Pair style ice/contact: rolling friction mu_r must be >= 0, got {}", mu_roll);
      iarg += 2;
    } else if (key == "thickness") {
      if (iarg + 1 >= narg) error->all(FLERR, "Pair style ice/contact: keyword 'thickness' needs a value");
      thickness2d = IceInput::number(lmp, "Pair style ice/contact", "keyword thickness", arg[iarg + 1]);
      if (thickness2d <= 0.0)
        error->all(FLERR, "Pair style ice/contact: thickness must be > 0, got {}", thickness2d);
      if (domain->dimension != 2)
        error->all(FLERR, "Pair style ice/contact: keyword thickness (the depth of a 2d contact) applies to "
                   "2d runs only; this run is 3d, where the contact area follows from the overlap");
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Pair style ice/contact: unknown keyword '{}' (expected maxpartner, rolling, "
                 "thickness or dtcheck)",
                 key);
    }
  }
}

void PairIceContact::parse_coeff_values(int narg, char **arg, const char *strength_name,
                                        double values[5])
{
  if (narg != 7)
    error->all(FLERR,
               "Pair style {}: pair_coeff needs 7 arguments 'I J E nu mu {} zeta', got {}",
               style_name, strength_symbol, narg);
  const char *names[5] = {"Young's modulus E", "Poisson ratio nu", "friction coefficient mu",
                          strength_name, "damping ratio zeta"};
  for (int k = 0; k < 5; k++)
    values[k] = IceInput::number(lmp, "Pair style " + style_name,
                                 fmt::format("{} (pair_coeff arg {})", names[k], k + 3), arg[k + 2]);
  if (!(values[0] > 0.0))
    error->all(FLERR, "Pair style {}: {} must be > 0, got {} (pair_coeff arg 3)", style_name, names[0],
               values[0]);
  if (!(values[1] > -1.0 && values[1] <= 0.5))
    error->all(FLERR, "Pair style {}: {} must be in (-1, 0.5], got {} (pair_coeff arg 4)", style_name,
               names[1], values[1]);
  if (!(values[2] >= 0.0))
    error->all(FLERR, "Pair style {}: {} must be >= 0, got {} (pair_coeff arg 5)", style_name, names[2],
               values[2]);
  if (!(values[3] >= 0.0))
    error->all(FLERR, "Pair style {}: {} must be >= 0 (0 = no limit), got {} (pair_coeff arg 6)",
               style_name, names[3], values[3]);
  if (!(values[4] >= 0.0 && values[4] < 1.0))
    error->all(FLERR, "Pair style {}: {} must be in [0, 1), got {} (pair_coeff arg 7)", style_name,
               names[4], values[4]);
}

void PairIceContact::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Pair style {}: pair_coeff needs 7 arguments 'I J E nu mu {} zeta', got {}",
               style_name, strength_symbol, narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  double val[5];
  parse_coeff_values(narg, arg, strength_label, val);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      E[i][j] = val[0];
      nu[i][j] = val[1];
      mu[i][j] = val[2];
      strength[i][j] = val[3];
      zeta[i][j] = val[4];
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Pair style {}: pair_coeff {} {} sets no type pair", style_name, arg[0], arg[1]);
}

// I != J without pair_coeff: E harmonic mean (springs in series), nu arithmetic mean,
// mu and zeta geometric means, strength the smaller of the two non-zero values
void PairIceContact::mix(int i, int j)
{
  E[i][j] = 2.0 * E[i][i] * E[j][j] / (E[i][i] + E[j][j]);
  nu[i][j] = 0.5 * (nu[i][i] + nu[j][j]);
  mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
  zeta[i][j] = std::sqrt(zeta[i][i] * zeta[j][j]);
  const double si = strength[i][i], sj = strength[j][j];
  strength[i][j] = (si > 0.0 && sj > 0.0) ? std::min(si, sj) : std::max(si, sj);
}

/* ---------------------------------------------------------------------- */

void PairIceContact::check_common(int need_dimension)
{
  const std::string &s = style_name;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair style {} requires per-atom radius, mass, omega and torque: use atom_style "
               "sphere or bpm/sphere",
               s);
  if (need_dimension && domain->dimension != need_dimension)
    error->all(FLERR, "Pair style {} is for {}D runs only (dimension {})", s, need_dimension,
               need_dimension);
  if (force->newton_pair)
    error->all(FLERR,
               "Pair style {} requires newton_pair off, so that each owner keeps its own copy of "
               "the contact history: use 'newton off'",
               s);
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style {} needs ghost-atom velocities: use 'comm_modify vel yes'", s);

  // bonded systems: pairs with special weight 0 are skipped, and while bonded pairs are in the
  // list (special_bonds lj 1-2 weight != 0) a pair joined by an intact bond is skipped
  bonds_active = 0;
  skip_bonded = 0;
  if (atom->molecular == Atom::MOLECULAR && atom->num_bond && atom->bond_atom) {
    bonds_active = 1;
    if (force->special_lj[1] != 0.0) {
      skip_bonded = 1;
      if (force->newton_bond)
        error->all(FLERR,
                   "Pair style {}: bonded pairs are in the pair neighbour list (special_bonds lj 1-2 "
                   "weight {}), but with newton_bond on only one atom of a bond holds it, so an "
                   "intact bond cannot be told from a broken one; use 'newton off' (newton_bond off)",
                   s, force->special_lj[1]);
    }
  }

  // per-type largest radius and smallest mass, for the cutoff and the time-step check
  const int n = atom->ntypes;
  auto *rloc = new double[n + 1];
  auto *mloc = new double[n + 1];
  for (int t = 0; t <= n; t++) {
    rloc[t] = 0.0;
    mloc[t] = -DBL_MAX;
  }
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rloc[t] = std::max(rloc[t], atom->radius[i]);
    mloc[t] = std::max(mloc[t], -atom->rmass[i]);
  }
  MPI_Allreduce(rloc, maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mloc, minmass, n + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int t = 0; t <= n; t++) minmass[t] = -minmass[t];
  delete[] rloc;
  delete[] mloc;

  neighbor->add_request(this, NeighConst::REQ_SIZE);
  velocities = FixIceVelocities::use(lmp, fmt::format("Pair style {}", s).c_str());
  dt_checked = 0.0;
}

// under pair_style hybrid/overlay this style may be listed more than once: each instance keeps its
// own contact history, in stores named after its place among the instances ("_2" for the second),
// the same in every run and after read_restart
std::string PairIceContact::instance_suffix()
{
  if (force->pair == this) return "";
  std::vector<Pair *> seen;
  int mine = 0;
  for (int k = 1; k <= 1000; k++) {
    Pair *p = force->pair_match(style_name, 1, k);
    if (!p || std::find(seen.begin(), seen.end(), p) != seen.end()) break;
    seen.push_back(p);
    if (p == this) mine = k;
  }
  return (seen.size() > 1 && mine > 1) ? "_" + std::to_string(mine) : "";
}

void PairIceContact::init_style()
{
  check_common(0);

  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i + 1; j <= n; j++)
      if (!setflag[i][j]) mix(i, j);

  int friction = 0, plastic = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (mu[i][j] > 0.0) friction = 1;
      if (strength[i][j] > 0.0) plastic = 1;
    }
  const int rolling = mu_roll > 0.0 ? 1 : 0;
  history_active = friction || plastic;
  history->init(maxpartner, instance_suffix());

  // the code path is chosen here, once: disabled features cost nothing per pair
  evalfn = ice_dispatch<4>(friction * 8 + plastic * 4 + rolling * 2 + bonds_active, [](auto I) {
    constexpr int b = decltype(I)::value;
    return &PairIceContact::eval<ice_bit<3>(b), ice_bit<2>(b), ice_bit<1>(b), ice_bit<0>(b)>;
  });
  law_features = friction * 4 + plastic * 2 + rolling;
}

double PairIceContact::init_one(int i, int j)
{
  if (!setflag[i][j]) mix(i, j);
  for (auto p : {std::make_pair(i, j), std::make_pair(j, i)}) {
    const int a = p.first, b = p.second;
    E[a][b] = E[i][j];
    nu[a][b] = nu[i][j];
    mu[a][b] = mu[i][j];
    strength[a][b] = strength[i][j];
    zeta[a][b] = zeta[i][j];
    Coeff &c = coeffs[a][b];
    c.E = E[i][j];
    c.nu = nu[i][j];
    c.ktr = icedem::tangential_stiffness_ratio(nu[i][j]);
    c.sqrt_ktr = std::sqrt(c.ktr);
    c.mu = mu[i][j];
    c.strength = strength[i][j];
    c.zeta = zeta[i][j];
    c.law = icedem::BlockCoeff{c.E, c.ktr, c.sqrt_ktr, c.mu, c.strength, c.zeta, mu_roll};
  }
  // contact reaches at most the sum of the largest radii of the two types
  return maxrad[i] + maxrad[j];
}

double PairIceContact::stiffness_bound(int i, int j)
{
  if (maxrad[i] <= 0.0 || maxrad[j] <= 0.0) return 0.0;
  return icedem::effective_radius(maxrad[i], maxrad[j]);
}

// The critical step over all type pairs, from the largest k_n (stiffness_bound) and the lightest atoms, is
// the smaller of two modes' contact_critical_step (core/timestep.h): normal, omega^2 = k_n/m*, damping rate
// gamma_n/m*; tangential with the rotation of solid spheres, omega^2 = k_t (1/m_i + r_i^2/I_i + 1/m_j +
// r_j^2/I_j) <= 3.5 k_t/m* (I >= 0.4 m r^2), rate <= 3.5 gamma_t/m*. Both omega and the rates grow as
// the masses shrink and k_n grows, so the bounds give a safe step. Collective: every rank decides alike.
void PairIceContact::check_time_step()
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
      const double dt_t =
          icedem::contact_critical_step(icedem::kTangentialModeFactor * kt / meff,
                                        icedem::kTangentialModeFactor * icedem::dashpot(zeta[i][j], kt, meff) / meff);
      const double dtc = std::min(dt_n, dt_t);
      if (dtc < worst) {
        worst = dtc;
        wi = i;
        wj = j;
      }
    }
  if (update->dt > worst)
    error->all(FLERR,
               "Pair style {}: timestep {:.10g} exceeds the critical contact step {:.10g} (ratio {:.4f}) of "
               "types {} {} (stiffest pair, lightest atoms, normal and tangential modes with damping ratio "
               "{}); reduce the timestep or use pair_style keyword 'dtcheck no'",
               style_name, update->dt, worst, update->dt / worst, wi, wj, zeta[wi][wj]);
  dt_checked = update->dt;
}

// the check runs at the setup of every run (check_common clears dt_checked) and whenever the time
// step changes (fix dt/reset, a timestep command between runs): one comparison per step
void PairIceContact::watch_time_step()
{
  if (dtcheck && update->dt != dt_checked) check_time_step();
}

/* ---------------------------------------------------------------------- */

bool PairIceContact::bonded(int i, int j, const int *num_bond, int *const *bond_type,
                            tagint *const *bond_atom, const tagint *tag)
{
  const tagint tj = tag[j];
  const int nb = num_bond[i];
  for (int m = 0; m < nb; m++)
    if (bond_atom[i][m] == tj && bond_type[i][m] > 0) return true;
  return false;
}

// the dashpots see atom->v and atom->omega, except at the setup of a run that continues the last
// evaluation, where they see the velocities of that evaluation (fix_ice_velocities.h)
void PairIceContact::prepare_velocities()
{
  vel = atom->v;
  omg = atom->omega;
  if (update->setupflag) velocities->setup_velocities(vel, omg);
}

void PairIceContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  watch_time_step();
  prepare_velocities();
  (this->*evalfn)();
}

template <int FRICTION, int PLASTIC, int ROLLING, int BONDS> void PairIceContact::eval()
{
  constexpr int HISTORY = FRICTION || PLASTIC;
  double **x = atom->x, **v = vel, **f = atom->f;
  double **omega = omg, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int *num_bond = atom->num_bond;
  int *const *bond_type = atom->bond_type;
  tagint *const *bond_atom = atom->bond_atom;
  const bool update_history = !update->setupflag;
  const double dt = update->dt;
  const bool dim2 = domain->dimension == 2;
  const double t2d = thickness2d;
  const double *special_lj = force->special_lj;
  const int skip = skip_bonded;

  double ncontact = 0.0, nplastic = 0.0, nsliding = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  if (HISTORY) history->begin_step(list);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const int itype = type[i];
    short *hint = HISTORY ? history->hints(ii) : nullptr;
    if (HISTORY)    // start loading the rows of i's current contact partners
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (j < nlocal && hint[2 * jj + 1] >= 0) history->prefetch(j, hint[2 * jj + 1]);
      }
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx0 = x[i][0] - x[j][0], dy0 = x[i][1] - x[j][1], dz0 = x[i][2] - x[j][2];
      const double rsq = dx0 * dx0 + dy0 * dy0 + dz0 * dz0;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) {
        if (HISTORY) {
          history->release(i, tag[j], hint[2 * jj]);
          if (j < nlocal) history->release(j, tag[i], hint[2 * jj + 1]);
        }
        continue;
      }
      if (BONDS) {
        const int sb = (jlist[jj] >> SBBITS) & 3;
        if (sb && special_lj[sb] == 0.0) continue;
        if (skip && bonded(i, j, num_bond, bond_type, bond_atom, tag)) continue;
      }
      if (tag[i] == tag[j]) continue;
      if (HISTORY && j < nlocal) history->prefetch(j, hint[2 * jj + 1]);

      // compute from the lower-tag atom's side, so every owner does the same arithmetic
      const bool swap = tag[i] > tag[j];
      const int a = swap ? j : i, b = swap ? i : j;
      const Coeff &c = coeffs[itype][type[j]];
      const Vec3 d{x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      const double r = std::sqrt(rsq);
      const double rinv = 1.0 / r;
      const Vec3 nrm = rinv * d;
      const double ra = radius[a], rb = radius[b];
      const double delta = radsum - r;
      icedem::BlockPair p;
      p.n = nrm;
      p.rsq = rsq;
      p.rinv = rinv;
      p.ra = ra;
      p.rb = rb;
      p.delta = delta;
      p.depth_2d = dim2 ? (t2d > 0.0 ? t2d : 2.0 * std::min(ra, rb)) : 0.0;
      p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], v[a][2] - v[b][2]};
      if (FRICTION || ROLLING) {
        p.wa = icedem::from_array(omega[a]);
        p.wb = icedem::from_array(omega[b]);
      }
      p.meff = icedem::effective_mass(rmass[a], rmass[b]);

      double *hi = nullptr, *hj = nullptr;
      icedem::BlockHistory h;
      if (HISTORY) {
        hi = history->touch(i, tag[j], hint[2 * jj]);
        if (j < nlocal) hj = history->touch(j, tag[i], hint[2 * jj + 1]);
        h.xi = Vec3{hi[H_XI0], hi[H_XI1], hi[H_XI2]};
        h.delta_p = hi[H_DELTA_P];
      }
      const icedem::BlockForces out =
          icedem::block_contact<FRICTION, PLASTIC, ROLLING>(c.law, p, h, dt, update_history);
      if (HISTORY && update_history)
        for (double *hs : {hi, hj}) {
          if (!hs) continue;
          hs[H_XI0] = h.xi.x;
          hs[H_XI1] = h.xi.y;
          hs[H_XI2] = h.xi.z;
          hs[H_DELTA_P] = h.delta_p;
          hs[H_PLASTIC] = out.on_cap ? 1.0 : 0.0;
          hs[H_SLIDING] = out.sliding ? 1.0 : 0.0;
        }
      const Vec3 &fvec = out.f, &tq_a = out.torque_a, &tq_b = out.torque_b;
      const bool on_cap = out.on_cap, sliding = out.sliding;

      // force fvec and torque tq_a act on a; -fvec and tq_b on b
      const double sgn = swap ? -1.0 : 1.0;
      f[i][0] += sgn * fvec.x;
      f[i][1] += sgn * fvec.y;
      f[i][2] += sgn * fvec.z;
      const Vec3 &ti = swap ? tq_b : tq_a;
      const Vec3 &tj = swap ? tq_a : tq_b;
      if (FRICTION || ROLLING) icedem::add_to_array(torque[i], ti);
      const double w = j < nlocal ? 1.0 : 0.5;
      if (j < nlocal) {
        f[j][0] -= sgn * fvec.x;
        f[j][1] -= sgn * fvec.y;
        f[j][2] -= sgn * fvec.z;
        if (FRICTION || ROLLING) icedem::add_to_array(torque[j], tj);
      }
      ncontact += w;
      if (PLASTIC && on_cap) nplastic += w;
      if (FRICTION && sliding) nsliding += w;

      if (evflag) ev_tally_xyz(i, j, nlocal, 0, out.energy, 0.0, fvec.x, fvec.y, fvec.z, d.x, d.y, d.z);
    }
  }
  if (HISTORY) history->end_step();
  pvector[0] = ncontact;
  pvector[1] = nplastic;
  pvector[2] = nsliding;
}

/* ---------------------------------------------------------------------- */

bool PairIceContact::single_in_contact(int i, int j, double rsq, double &fforce)
{
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  fforce = 0.0;
  const double radsum = atom->radius[i] + atom->radius[j];
  if (rsq >= radsum * radsum) return false;
  return !(skip_bonded && i < atom->nlocal &&
           bonded(i, j, atom->num_bond, atom->bond_type, atom->bond_atom, atom->tag));
}

/* ---------------------------------------------------------------------- */

namespace {
// the core law with the features compute() runs with (chosen at init), for single()
icedem::BlockForces block_law(int features, const icedem::BlockCoeff &c, const icedem::BlockPair &p,
                              icedem::BlockHistory &h)
{
  using icedem::block_contact;
  switch (features) {
    case 0: return block_contact<false, false, false>(c, p, h, 0.0, false);
    case 1: return block_contact<false, false, true>(c, p, h, 0.0, false);
    case 2: return block_contact<false, true, false>(c, p, h, 0.0, false);
    case 3: return block_contact<false, true, true>(c, p, h, 0.0, false);
    case 4: return block_contact<true, false, false>(c, p, h, 0.0, false);
    case 5: return block_contact<true, false, true>(c, p, h, 0.0, false);
    case 6: return block_contact<true, true, false>(c, p, h, 0.0, false);
    default: return block_contact<true, true, true>(c, p, h, 0.0, false);
  }
}
}    // namespace

// normal force / r as fforce; svector: fn, |ft|, overlap, plastic offset, plastic, sliding.
// The law is compute()'s (core block_contact), evaluated from the lower-ID atom's side with the
// stored history and the current velocities, without moving the history on.
double PairIceContact::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                              double /*factor_lj*/, double &fforce)
{
  if (!single_in_contact(i, j, rsq, fforce)) return 0.0;
  const tagint *tag = atom->tag;
  const int a = tag[i] < tag[j] ? i : j, b = a == i ? j : i;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double r = std::sqrt(rsq);
  icedem::BlockPair p;
  p.rsq = rsq;
  p.rinv = 1.0 / r;
  p.n = p.rinv * Vec3{x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
  p.ra = atom->radius[a];
  p.rb = atom->radius[b];
  p.delta = p.ra + p.rb - r;
  p.depth_2d = domain->dimension == 2 ? (thickness2d > 0.0 ? thickness2d : 2.0 * std::min(p.ra, p.rb)) : 0.0;
  p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], v[a][2] - v[b][2]};
  p.wa = icedem::from_array(omega[a]);
  p.wb = icedem::from_array(omega[b]);
  p.meff = icedem::effective_mass(atom->rmass[a], atom->rmass[b]);
  const double *h = history_active ? history->find(i, tag[j]) : nullptr;
  icedem::BlockHistory hist;
  if (h) {
    hist.xi = Vec3{h[H_XI0], h[H_XI1], h[H_XI2]};
    hist.delta_p = h[H_DELTA_P];
  }
  const icedem::BlockForces out = block_law(law_features, coeffs[itype][jtype].law, p, hist);
  fforce = out.fn / r;
  svector[0] = out.fn;
  svector[1] = icedem::norm(out.f - out.fn * p.n);
  svector[2] = p.delta;
  if (h) {
    svector[3] = hist.delta_p;
    svector[4] = h[H_PLASTIC];
    svector[5] = h[H_SLIDING];
  }
  return out.energy;
}

/* ---------------------------------------------------------------------- */

void PairIceContact::write_restart(FILE *fp)
{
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

void PairIceContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double vals[5];
        if (me == 0) utils::sfread(FLERR, vals, sizeof(double), 5, fp, nullptr, error);
        MPI_Bcast(vals, 5, MPI_DOUBLE, 0, world);
        E[i][j] = vals[0];
        nu[i][j] = vals[1];
        mu[i][j] = vals[2];
        strength[i][j] = vals[3];
        zeta[i][j] = vals[4];
      }
    }
}

void PairIceContact::write_restart_settings(FILE *fp)
{
  fwrite(&maxpartner, sizeof(int), 1, fp);
  fwrite(&dtcheck, sizeof(int), 1, fp);
  fwrite(&mu_roll, sizeof(double), 1, fp);
  fwrite(&thickness2d, sizeof(double), 1, fp);
}

void PairIceContact::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &maxpartner, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dtcheck, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &mu_roll, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &thickness2d, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&maxpartner, 1, MPI_INT, 0, world);
  MPI_Bcast(&dtcheck, 1, MPI_INT, 0, world);
  MPI_Bcast(&mu_roll, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&thickness2d, 1, MPI_DOUBLE, 0, world);
}

// data files hold coefficients and atoms only: the contact history is lost (called on rank 0)
void PairIceContact::warn_history_not_written()
{
  if (history_active && comm->me == 0)
    error->warning(FLERR, "Pair style {}: write_data does not store the contact history (tangential "
                   "springs, plastic offsets{}): after read_data every contact starts afresh; use "
                   "write_restart to continue a run", style_name,
                   style_name == "ice/floe" ? ", failed and sliding state" : ", sliding state");
}

void PairIceContact::write_data(FILE *fp)
{
  warn_history_not_written();
  for (int i = 1; i <= atom->ntypes; i++)
    fmt::print(fp, "{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, E[i][i], nu[i][i], mu[i][i],
               strength[i][i], zeta[i][i]);
}

void PairIceContact::write_data_all(FILE *fp)
{
  warn_history_not_written();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) mix(i, j);
      fmt::print(fp, "{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, j, E[i][j], nu[i][j], mu[i][j],
                 strength[i][j], zeta[i][j]);
    }
}

void *PairIceContact::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "E") == 0) return (void *) E;
  if (strcmp(name, "nu") == 0) return (void *) nu;
  if (strcmp(name, "mu") == 0) return (void *) mu;
  if (strcmp(name, "zeta") == 0) return (void *) zeta;
  if (strcmp(name, "strength") == 0) return (void *) strength;
  if (strcmp(name, "overlap_bound") == 0 && allocated) {
    fill_overlap_bound();
    return (void *) overlap_bound;
  }
  if (strcmp(name, "overlap_exempt") == 0) {
    dim = 0;
    return overlap_exempt_column >= 0 ? (void *) &overlap_exempt_column : nullptr;
  }
  return nullptr;
}

// With the plastic cap (sigma_p > 0) the normal force stays at sigma_p times the contact area
// however deep the overlap, so blocks can be pushed right through each other: no bound (0).
// Without it the elastic force grows without limit, and the loose geometric bound is promised:
// the smaller block's centre does not enter the other. Per type pair, from the mixed coefficients.
void PairIceContact::fill_overlap_bound()
{
  const int n = atom->ntypes + 1;
  memory->destroy(overlap_bound);
  memory->create(overlap_bound, n, n, "pair:overlap_bound");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      const int lo = std::min(i, j), hi = std::max(i, j);    // coefficients are kept for i <= j
      overlap_bound[i][j] = (lo > 0 && strength[lo][hi] > 0.0) ? 0.0 : GEOMETRIC_OVERLAP_BOUND;
    }
}

double PairIceContact::memory_usage()
{
  const int n = atom->ntypes + 1;
  return static_cast<double>(n) * n * (6 * sizeof(double) + sizeof(Coeff) + sizeof(int));
}

