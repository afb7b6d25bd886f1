/* ----------------------------------------------------------------------
   IceDEM: pair_style ice/contact, see pair_ice_contact.h and
   docs/pair_ice_contact.md
------------------------------------------------------------------------- */

#include "pair_ice_contact.h"

#include "contact_history.h"
#include "fix_ice_energy.h"
#include "ice_cite.h"
#include "ice_dispatch.h"
#include "ice_param.h"
#include "pair_ice_loop.h"
#include "core/block_contact.h"
#include "core/contact.h"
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
#include <cmath>

using namespace LAMMPS_NS;
using icedem::Vec3;

PairIceContact::PairIceContact(LAMMPS *lmp) :
    PairIceBase(lmp, "ice/contact", "ICE_CONTACT_HISTORY", H_NHIST, PLASTIC_PRESSURE)
{
  IceCite::add(lmp, IceCite::BLOCK_CONTACT);
  plastic_term = FixIceEnergy::PLASTIC;
  spring_carrier = FixIceEnergy::CONTACT_SPRINGS;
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

// the core law's coefficients of type pair (i, j)
void PairIceContact::set_law(int i, int j)
{
  const Coeff &c = coeffs[i][j];
  laws[i][j] = icedem::BlockCoeff{c.E, c.ktr, c.sqrt_ktr, c.mu, c.sigma_p, c.zeta, mu_roll, core};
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
    } else if (key == "core") {
      if (iarg + 1 >= narg) error->all(FLERR, "Pair style ice/contact: keyword 'core' needs a value");
      core = IceInput::number(lmp, "Pair style ice/contact", "keyword core", arg[iarg + 1]);
      if (!(core > 0.0 && core < 0.5))
        error->all(FLERR, "Pair style ice/contact: core (the crushable overlap, as a fraction of the "
                   "smaller diameter) must be in (0, 0.5), got {}", core);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Pair style ice/contact: unknown keyword '{}' (expected maxpartner, rolling, "
                 "thickness, core or dtcheck)",
                 key);
    }
  }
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
  const int with_core = plastic && core > 0.0 ? 1 : 0;    // the core bounds the crushing only
  evalfn = ice_dispatch<5>(friction * 16 + plastic * 8 + rolling * 4 + with_core * 2 + bonds_active,
                           [](auto I) {
                             constexpr int b = decltype(I)::value;
                             return &PairIceContact::eval<ice_bit<4>(b), ice_bit<3>(b), ice_bit<2>(b),
                                                          ice_bit<1>(b), ice_bit<0>(b)>;
                           });
  law_features = friction * 8 + plastic * 4 + rolling * 2 + with_core;
}

double PairIceContact::stiffness_bound(int i, int j)
{
  if (maxrad[i] <= 0.0 || maxrad[j] <= 0.0) return 0.0;
  return icedem::effective_radius(maxrad[i], maxrad[j]);
}

void PairIceContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  watch_time_step();
  prepare_velocities();
  (this->*evalfn)();
}

namespace {
// the core law's result as the contact loop takes it (marked: on the plastic cap)
PairIceContact::Action action_of(const icedem::BlockForces &out, bool marked, bool sliding)
{
  return PairIceContact::Action{out.f, out.torque_a, out.torque_b, out.energy, marked, sliding,
                                out.f_damp_n, out.f_damp_t, out.tq_damp_a, out.tq_damp_b,
                                out.plastic_work, out.slip_work, out.spring_before, out.spring_after};
}
}    // namespace

template <int FRICTION, int PLASTIC, int ROLLING, int CORE, int BONDS> void PairIceContact::eval()
{
  constexpr bool HISTORY = FRICTION || PLASTIC;
  double **v = vel, **omega = omg;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type;
  const bool update_history = !update->setupflag;
  const double dt = update->dt;
  const double depth_2d = domain->dimension == 2 ? thickness2d : 0.0;

  const Counts n = contact_loop<HISTORY, BONDS, FRICTION || ROLLING, true>([&](const Touch &t) {
    const int a = t.a, b = t.b;
    const icedem::BlockCoeff &law = laws[type[t.i]][type[t.j]];
    icedem::BlockPair p;
    const double r = std::sqrt(t.rsq);
    p.rinv = 1.0 / r;
    p.n = p.rinv * t.d;
    p.rsq = t.rsq;
    p.ra = radius[a];
    p.rb = radius[b];
    p.delta = p.ra + p.rb - r;
    p.depth_2d = depth_2d;
    p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], v[a][2] - v[b][2]};
    if (FRICTION || ROLLING) {
      p.wa = icedem::from_array(omega[a]);
      p.wb = icedem::from_array(omega[b]);
    }
    p.meff = icedem::effective_mass(rmass[a], rmass[b]);

    icedem::BlockHistory h;
    if (HISTORY) {
      h.xi = Vec3{t.hi[H_XI0], t.hi[H_XI1], t.hi[H_XI2]};
      h.delta_p = t.hi[H_DELTA_P];
      h.sliding = t.hi[H_SLIDING] != 0.0;
    }
    const icedem::BlockForces out =
        icedem::block_contact<FRICTION, PLASTIC, ROLLING, CORE>(law, p, h, dt, update_history);
    if (HISTORY && update_history)
      for (double *hs : {t.hi, t.hj}) {
        if (!hs) continue;
        hs[H_XI0] = h.xi.x;
        hs[H_XI1] = h.xi.y;
        hs[H_XI2] = h.xi.z;
        hs[H_DELTA_P] = h.delta_p;
        hs[H_PLASTIC] = out.on_cap ? 1.0 : 0.0;
        hs[H_SLIDING] = out.sliding ? 1.0 : 0.0;
      }
    return action_of(out, PLASTIC && out.on_cap, FRICTION && out.sliding);
  });
  pvector[0] = n.contacts;
  pvector[1] = n.marked;
  pvector[2] = n.sliding;
}

namespace {
// the core law with the features compute() runs with (chosen at init), for single()
icedem::BlockForces block_law(int features, const icedem::BlockCoeff &c, const icedem::BlockPair &p,
                              icedem::BlockHistory &h)
{
  return ice_dispatch<4>(features, [](auto I) {
    constexpr int b = decltype(I)::value;
    return &icedem::block_contact<ice_bit<3>(b), ice_bit<2>(b), ice_bit<1>(b), ice_bit<0>(b)>;
  })(c, p, h, 0.0, false);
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
  p.depth_2d = domain->dimension == 2 ? thickness2d : 0.0;
  p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], v[a][2] - v[b][2]};
  p.wa = icedem::from_array(omega[a]);
  p.wb = icedem::from_array(omega[b]);
  p.meff = icedem::effective_mass(atom->rmass[a], atom->rmass[b]);
  const double *h = history_active ? history->find(i, tag[j]) : nullptr;
  icedem::BlockHistory hist;
  if (h) {
    hist.xi = Vec3{h[H_XI0], h[H_XI1], h[H_XI2]};
    hist.delta_p = h[H_DELTA_P];
    hist.sliding = h[H_SLIDING] != 0.0;
  }
  const icedem::BlockForces out = block_law(law_features, laws[itype][jtype], p, hist);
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

void PairIceContact::write_restart_settings(FILE *fp)
{
  fwrite(&maxpartner, sizeof(int), 1, fp);
  fwrite(&dtcheck, sizeof(int), 1, fp);
  fwrite(&mu_roll, sizeof(double), 1, fp);
  fwrite(&thickness2d, sizeof(double), 1, fp);
  fwrite(&core, sizeof(double), 1, fp);
}

void PairIceContact::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &maxpartner, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dtcheck, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &mu_roll, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &thickness2d, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &core, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&maxpartner, 1, MPI_INT, 0, world);
  MPI_Bcast(&dtcheck, 1, MPI_INT, 0, world);
  MPI_Bcast(&mu_roll, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&thickness2d, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&core, 1, MPI_DOUBLE, 0, world);
}

// With the plastic cap (sigma_p > 0) the normal force stays at sigma_p times the contact area
// however deep the overlap, so blocks can be pushed right through each other: no bound (0).
// Without it the elastic force grows without limit, and the loose geometric bound is promised:
// the smaller block's centre does not enter the other. Per type pair, from the mixed coefficients.
void PairIceContact::fill_overlap_bound()
{
  reset_overlap_bound(GEOMETRIC_OVERLAP_BOUND);
  const int n = atom->ntypes + 1;
  // with the core: twice the crushable overlap core d_min = 2 core r_min, i.e. the core itself
  // compressed by as much again (a load of E R* core d_min), at most the geometric bound
  const double with_core = std::min(GEOMETRIC_OVERLAP_BOUND, 2.0 * 2.0 * core);
  for (int i = 1; i < n; i++)
    for (int j = 1; j < n; j++)
      if (strength[std::min(i, j)][std::max(i, j)] > 0.0)    // coefficients are kept for i <= j
        overlap_bound[i][j] = core > 0.0 ? with_core : 0.0;
}
