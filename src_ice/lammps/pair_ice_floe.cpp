/* ----------------------------------------------------------------------
   IceDEM: pair_style ice/floe, see pair_ice_floe.h and docs/pair_ice_floe.md
------------------------------------------------------------------------- */

#include "pair_ice_floe.h"

#include "contact_history.h"
#include "fix_ice_energy.h"
#include "ice_cite.h"
#include "ice_dispatch.h"
#include "ice_param.h"
#include "pair_ice_loop.h"
#include "core/contact.h"
#include "core/floe_contact.h"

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

PairIceFloe::PairIceFloe(LAMMPS *lmp) :
    PairIceBase(lmp, "ice/floe", "ICE_FLOE_HISTORY", F_NHIST, FAILURE_COEFFICIENT)
{
  IceCite::add(lmp, IceCite::FLOE_CONTACT);
  strength_label = "fracture toughness K_Ic";
  strength_symbol = "K_Ic";
  overlap_exempt_column = 4;    // single()'s failed flag: failed contacts overlap by design
  plastic_term = FixIceEnergy::FLOE_SLIP;
  spring_carrier = FixIceEnergy::FLOE_SPRINGS;
  comm_forward = 2;    // thickness, and radius when ridging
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
    } else if (key == "soften") {
      soften = IceInput::logical(lmp, "Pair style ice/floe", "keyword soften", arg[iarg + 1]);
    } else if (key == "exponent") {
      fail_exp = IceInput::number(lmp, "Pair style ice/floe", "failure exponent", arg[iarg + 1]);
      if (!(fail_exp > 0.0))
        error->all(FLERR, "Pair style ice/floe: failure exponent must be > 0, got {}", fail_exp);
    } else if (key == "width") {
      width = IceInput::number(lmp, "Pair style ice/floe", "contact width", arg[iarg + 1]);
      if (!(width > 0.0))
        error->all(FLERR, "Pair style ice/floe: contact width must be > 0 m, got {}", width);
    } else if (key == "heal") {
      heal_tau = IceInput::number(lmp, "Pair style ice/floe", "heal time tau", arg[iarg + 1]);
      if (heal_tau < 0.0)
        error->all(FLERR, "Pair style ice/floe: heal time tau must be >= 0 (0 = no healing), got {}",
                   heal_tau);
    } else {
      error->all(FLERR,
                 "Pair style ice/floe: unknown keyword '{}' (expected rho_w, rho_i, g, ridging, soften, "
                 "exponent, width, heal, maxpartner or dtcheck)",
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
  floe_evalfn = ice_dispatch<4>(friction * 8 + ridging * 4 + heal * 2 + bonds_active, [](auto I) {
    constexpr int b = decltype(I)::value;
    return &PairIceFloe::eval_floe<ice_bit<3>(b), ice_bit<2>(b), ice_bit<1>(b), ice_bit<0>(b)>;
  });
  law_features = friction * 2 + heal;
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

// An intact contact carries less than F_c = K_Ic w h^n with k_n = E h, h = min(h_i, h_j), so it
// overlaps by less than K_Ic w h^(n-1) / E, largest at the thickest h for n >= 1; the bound is
// twice that over the smallest radius of the two types (at most the geometric bound; the bound
// alone where K_Ic = 0 or n < 1). With healing, a healed contact keeps the overlap it
// failed at as its offset, so no bound is promised (0). Collective: reduces the radii.
void PairIceFloe::fill_overlap_bound()
{
  reset_overlap_bound(GEOMETRIC_OVERLAP_BOUND);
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
      else if (strength[lo][hi] > 0.0 && E[lo][hi] > 0.0 && r > 0.0 && h > 0.0 && fail_exp >= 1.0)
        b = std::min(b, 2.0 * icedem::floe_failure_force(strength[lo][hi] * width, h, h, fail_exp) /
                            (E[lo][hi] * h * r));
    }
  delete[] loc;
  delete[] rmin;
}

int PairIceFloe::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = thickness[list[k]];
    if (ridging) buf[m++] = atom->radius[list[k]];
  }
  return m;
}

void PairIceFloe::unpack_forward_comm(int n, int first, double *buf)
{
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
  if (comm_each_step) comm->forward_comm(this, ridging ? 2 : 1);
  prepare_velocities();
  if (ridging && atom->nmax > nmax_ridge) {
    nmax_ridge = atom->nmax;
    memory->destroy(ridge_area);
    memory->create(ridge_area, nmax_ridge, "pair:ridge_area");
  }
  (this->*floe_evalfn)();
}

namespace {
// the core law's result as the contact loop takes it (marked: failed; spins about z)
PairIceFloe::Action action_of(const icedem::FloeForces &out)
{
  return PairIceFloe::Action{out.f, Vec3{0.0, 0.0, out.tz_a}, Vec3{0.0, 0.0, out.tz_b}, out.energy,
                             out.failed, out.sliding, out.f_damp_n, out.f_damp_t,
                             Vec3{0.0, 0.0, out.tz_damp_a}, Vec3{0.0, 0.0, out.tz_damp_b},
                             out.slip_surface_work, out.slip_work, out.spring_before, out.spring_after};
}

// a contact's history from its row (the F_ layout of pair_ice_floe.h), and back into the row
icedem::FloeHistory history_of(const double *hs)
{
  using P = PairIceFloe;
  return icedem::FloeHistory{Vec3{hs[P::F_XI0], hs[P::F_XI1], 0.0}, hs[P::F_DELTA_P], hs[P::F_FAILED] != 0.0,
                             hs[P::F_AREA], hs[P::F_TFAIL], hs[P::F_SLIDING] != 0.0};
}

template <bool FRICTION> void store_history(double *hs, const icedem::FloeHistory &h, bool sliding)
{
  using P = PairIceFloe;
  if (FRICTION) {
    hs[P::F_XI0] = h.xi.x;
    hs[P::F_XI1] = h.xi.y;
  }
  hs[P::F_DELTA_P] = h.delta_p;
  hs[P::F_FAILED] = h.failed;
  hs[P::F_SLIDING] = sliding ? 1.0 : 0.0;
  hs[P::F_AREA] = h.area;
  hs[P::F_TFAIL] = h.tfail;
}
}    // namespace

icedem::FloeCoeff PairIceFloe::law_of(const Coeff &c) const
{
  return icedem::FloeCoeff{c.E, c.ktr, c.mu, c.K_Ic, c.zeta, rho_w, rho_i, gravity, heal_tau,
                           width, fail_exp, soften != 0};
}

template <int FRICTION, int RIDGE, int HEAL, int BONDS> void PairIceFloe::eval_floe()
{
  double **v = vel, **omega = omg;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double *th = thickness;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const bool update_history = !update->setupflag;
  const double dt = update->dt;
  double *dA = ridge_area;
  if (RIDGE)
    for (int i = 0; i < nlocal; i++) dA[i] = 0.0;

  const Counts n = contact_loop<true, BONDS, FRICTION, false>([&](const Touch &t) {
    const int a = t.a, b = t.b;
    const Coeff &c = coeffs[type[t.i]][type[t.j]];
    icedem::FloePair p;
    p.r = std::sqrt(t.rsq);
    p.n = (1.0 / p.r) * t.d;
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
    const icedem::FloeCoeff law = law_of(c);

    icedem::FloeHistory h = history_of(t.hi);
    const icedem::FloeForces out = icedem::floe_contact<FRICTION, RIDGE, HEAL>(law, p, h, dt, update_history);
    if (RIDGE && out.ridge_a + out.ridge_b > 0.0) {    // each floe its share: the thinner one ridges
      dA[t.i] += t.i == a ? out.ridge_a : out.ridge_b;
      if (t.j < nlocal) dA[t.j] += t.j == a ? out.ridge_a : out.ridge_b;
    }
    if (update_history)
      for (double *hs : {t.hi, t.hj})
        if (hs) store_history<FRICTION>(hs, h, out.sliding);
    return action_of(out);
  });

  // volume-conserving ridging: the plan area each owned floe lost this step is applied at the
  // start of the next step (so that this step's forces, and a restart's setup, see one geometry)
  if (RIDGE && update_history)
    for (int i = 0; i < nlocal; i++)
      if (dA[i] > 0.0) history->state(i, ContactHistory::PENDING_AREA) += dA[i];
  pvector[0] = n.contacts;
  pvector[1] = n.marked;
  pvector[2] = n.sliding;
}

/* ---------------------------------------------------------------------- */

namespace {
// the core law with the features compute() runs with (chosen at init), for single()
icedem::FloeForces floe_law(int features, const icedem::FloeCoeff &c, const icedem::FloePair &p,
                            icedem::FloeHistory &h)
{
  return ice_dispatch<2>(features, [](auto I) {
    constexpr int b = decltype(I)::value;
    return &icedem::floe_contact<ice_bit<1>(b), false, ice_bit<0>(b)>;    // no ridging: read only
  })(c, p, h, 0.0, false);
}
}    // namespace

// normal force / r as fforce; svector: fn, |ft|, overlap, plastic offset, failed, sliding.
// The law is compute()'s (core floe_contact), evaluated from the lower-ID floe's side with the
// stored history and the current velocities, without moving the history on.
double PairIceFloe::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                           double /*factor_lj*/, double &fforce)
{
  if (!single_in_contact(i, j, rsq, fforce)) return 0.0;
  const tagint *tag = atom->tag;
  const int a = tag[i] < tag[j] ? i : j, b = a == i ? j : i;
  const double *th = atom->dvector[thickness_index];
  const Coeff &c = coeffs[itype][jtype];
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  icedem::FloePair p;
  p.r = std::sqrt(rsq);
  p.n = (1.0 / p.r) * Vec3{x[a][0] - x[b][0], x[a][1] - x[b][1], 0.0};
  p.ra = atom->radius[a];
  p.rb = atom->radius[b];
  p.delta = p.ra + p.rb - p.r;
  p.ha = th[a];
  p.hb = th[b];
  p.dv = Vec3{v[a][0] - v[b][0], v[a][1] - v[b][1], 0.0};
  p.wa = omega[a][2];
  p.wb = omega[b][2];
  p.meff = icedem::effective_mass(atom->rmass[a], atom->rmass[b]);
  const double *h = history->find(i, tag[j]);
  icedem::FloeHistory hist;
  if (h) hist = history_of(h);
  const icedem::FloeCoeff law = law_of(c);
  const icedem::FloeForces out = floe_law(law_features, law, p, hist);
  fforce = out.fn / p.r;
  svector[0] = out.fn;
  svector[1] = icedem::norm(out.f - out.fn * p.n);
  svector[2] = p.delta;
  if (h) {
    svector[3] = hist.delta_p;
    svector[4] = h[F_FAILED];
    svector[5] = h[F_SLIDING];
  }
  return out.energy;
}

void PairIceFloe::write_restart_settings(FILE *fp)
{
  fwrite(&maxpartner, sizeof(int), 1, fp);
  fwrite(&dtcheck, sizeof(int), 1, fp);
  fwrite(&ridging, sizeof(int), 1, fp);
  fwrite(&soften, sizeof(int), 1, fp);
  const double vals[6] = {rho_w, rho_i, gravity, heal_tau, width, fail_exp};
  fwrite(vals, sizeof(double), 6, fp);
}

void PairIceFloe::read_restart_settings(FILE *fp)
{
  int ivals[4];
  double vals[6];
  if (comm->me == 0) {
    utils::sfread(FLERR, ivals, sizeof(int), 4, fp, nullptr, error);
    utils::sfread(FLERR, vals, sizeof(double), 6, fp, nullptr, error);
  }
  MPI_Bcast(ivals, 4, MPI_INT, 0, world);
  MPI_Bcast(vals, 6, MPI_DOUBLE, 0, world);
  maxpartner = ivals[0];
  dtcheck = ivals[1];
  ridging = ivals[2];
  soften = ivals[3];
  rho_w = vals[0];
  rho_i = vals[1];
  gravity = vals[2];
  heal_tau = vals[3];
  width = vals[4];
  fail_exp = vals[5];
}

double PairIceFloe::memory_usage()
{
  return PairIceBase::memory_usage() + static_cast<double>(nmax_ridge) * sizeof(double);
}
