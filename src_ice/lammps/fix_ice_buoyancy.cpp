/* ----------------------------------------------------------------------
   IceDEM: fix ice/buoyancy, see fix_ice_buoyancy.h and docs/fix_ice_buoyancy.md
------------------------------------------------------------------------- */

#include "fix_ice_buoyancy.h"

#include "ice_cite.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "core/buoyancy.h"
#include "core/timestep.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *const STYLE = "Fix ice/buoyancy";

FixIceBuoyancy::FixIceBuoyancy(LAMMPS *lmp, int narg, char **arg) :
    FixIceWater(lmp, narg, arg, STYLE, 5,
                "fix ID group ice/buoyancy rho_w level [g value] [axis y|z] [shape ...] [dtcheck yes|no]", 4)
{
  int iarg = 5;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    const int next = parse_water_keyword(narg, arg, iarg);
    if (next != iarg) {
      iarg = next;
    } else if (key == "g") {
      need_values(narg, arg, iarg, 1, "g");
      gravity.parse(lmp, STYLE, "keyword g", arg[iarg + 1], IceParam::NONNEGATIVE);
      iarg += 2;
    } else if (key == "dtcheck") {
      need_values(narg, arg, iarg, 1, "yes or no");
      dtcheck = IceInput::logical(lmp, STYLE, "keyword dtcheck", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", STYLE, key);
    }
  }

  energy_global_flag = 1;
  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  global_freq = 1;
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  dynamic_group_allow = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  for (int i = 0; i < atom->nmax; i++) fraction[i] = 0.0;
}

FixIceBuoyancy::~FixIceBuoyancy()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(fraction);
}

int FixIceBuoyancy::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

void FixIceBuoyancy::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "{} does not support run_style respa", STYLE);
  rho_w.init(lmp);
  level.init(lmp);
  if (gravity.is_set()) gravity.init(lmp);
  shape.init(lmp);
  apply = shape.is_column() ? &FixIceBuoyancy::apply_force<true> : &FixIceBuoyancy::apply_force<false>;
  masses_checked = false;    // masses may have been reset between runs
  dt_checked = 0.0;          // check the time step at this run's setup
}

void FixIceBuoyancy::setup(int vflag)
{
  resolve_gravity();
  post_force(vflag);
}

void FixIceBuoyancy::min_setup(int vflag)
{
  resolve_gravity();
  post_force(vflag);
}

// g is the keyword g, or else that of fix gravity, or else DEFAULT_G with a warning. Resolved at
// setup, after every fix's init, so a fix gravity defined after this fix counts too.
void FixIceBuoyancy::resolve_gravity()
{
  gvec = nullptr;
  std::string gid;
  const char *const axis_name = axis == 1 ? "y" : "z";
  for (auto *fix : modify->get_fix_by_style("^gravity")) {
    int dim = -1;
    auto *vec = static_cast<double *>(fix->extract("gvec", dim));
    if (!vec || dim != 1) continue;
    const double g = -vec[axis];
    double horizontal = 0.0;
    for (int k = 0; k < 3; k++)
      if (k != axis) horizontal = std::max(horizontal, std::fabs(vec[k]));
    if (!std::isfinite(g) || !(g > 0.0) || horizontal > 1e-9 * std::fabs(g))
      error->all(FLERR, "{} {}: fix gravity {} accelerates along ({}, {}, {}), not along -{}; buoyancy acts "
                 "along axis {}: point fix gravity along -{}, or give keyword g", STYLE, id, fix->id, vec[0],
                 vec[1], vec[2], axis_name, axis_name, axis_name);
    if (gvec && g != -gvec[axis])
      error->all(FLERR, "{} {}: fix gravity {} and fix gravity {} give different g ({} and {}); give "
                 "keyword g", STYLE, id, gid, fix->id, -gvec[axis], g);
    if (!gvec) {
      gvec = vec;
      gid = fix->id;
    }
  }
  if (gvec && gravity.is_set()) {
    const double g_fix = -gvec[axis], g_key = gravity.value(lmp);
    if (std::fabs(g_key - g_fix) > 1e-12 * std::fabs(g_fix))
      error->all(FLERR, "{} {}: keyword g = {} differs from g = {} of fix gravity {}; give the same value, "
                 "or leave out keyword g (the fix then takes g from fix gravity)", STYLE, id, g_key, g_fix,
                 gid);
  }
  if (!gvec && !gravity.is_set() && !warned_default_g) {
    warned_default_g = true;
    if (comm->me == 0)
      error->warning(FLERR, "{} {}: no fix gravity and no keyword g: using g = {} m/s^2", STYLE, id,
                     DEFAULT_G);
  }
}

// the g that scales the force now: keyword g, else fix gravity's, else DEFAULT_G (resolve_gravity)
double FixIceBuoyancy::current_g() const
{
  return gravity.is_set() ? gravity.value(lmp) : gvec ? -gvec[axis] : DEFAULT_G;
}

void FixIceBuoyancy::min_post_force(int vflag)
{
  post_force(vflag);
}

// the heave check runs at the setup of every run (init clears dt_checked) and whenever the time step
// changes (fix dt/reset, a timestep command between runs): one comparison per step otherwise
void FixIceBuoyancy::post_force(int /*vflag*/)
{
  if (dtcheck && update->whichflag == 1 && update->dt != dt_checked) check_heave_step();
  (this->*apply)();
}

// Heave of each particle of the group: stiffness k = rho_w g A_w with A_w its largest water-plane
// area (the footprint of a column), mass m, limit critical_step(k/m, 0) = 2/omega (core/timestep.h).
// fix ice/drag's linearly implicit drag only widens it (docs/fix_ice_buoyancy.md), so it is left out.
// Collective: the smallest limit over all ranks decides.
double FixIceBuoyancy::critical_heave_step()
{
  const double weight = rho_w.value(lmp) * current_g();
  const bool column = shape.is_column();
  const double height = column ? shape.height(lmp) : 0.0;
  const double rho_ice = column ? shape.rho_ice(lmp) : 0.0;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  double mine = 1e300;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || rmass[i] <= 0.0 || (!column && radius[i] <= 0.0)) continue;
    const double area = column ? icedem::column_footprint(rmass[i], rho_ice, height)
                               : icedem::waterplane_area_max(dimension, radius[i]);
    mine = std::min(mine, icedem::critical_step(weight * area / rmass[i], 0.0));
  }
  double dtc = 1e300;
  MPI_Allreduce(&mine, &dtc, 1, MPI_DOUBLE, MPI_MIN, world);
  return dtc;
}

void FixIceBuoyancy::check_heave_step()
{
  const double dtc = critical_heave_step();
  if (update->dt > dtc)
    error->all(FLERR,
               "{} {}: timestep {:.10g} exceeds the critical heave step {:.10g} (ratio {:.4f}): 2/omega with "
               "omega^2 = rho_w g A_w / m for the stiffest particle (A_w its largest water-plane area); "
               "reduce the timestep or use the fix keyword 'dtcheck no'",
               STYLE, id, update->dt, dtc, update->dt / dtc);
  dt_checked = update->dt;
}

// the shape is chosen once, at init: spheres/discs (radius) or columns (height H, footprint from the mass)
template <bool COLUMN> void FixIceBuoyancy::apply_force()
{
  const double rho = rho_w.value(lmp);
  const double surface = level.value(lmp);
  const double g = current_g();
  double height = 0.0, rho_ice = 0.0;
  if constexpr (COLUMN) {
    height = shape.height(lmp);
    rho_ice = shape.rho_ice(lmp);
  } else if (dimension == 2 && !masses_checked) {
    check_disc_masses(rho);
  }

  double **x = atom->x;
  double **f = atom->f;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double weight = rho * g;

  std::fill(sums, sums + NSUM, 0.0);
  for (int i = 0; i < nlocal; i++) {
    fraction[i] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    if ((COLUMN ? rmass[i] : radius[i]) <= 0.0) continue;
    const icedem::Floatation w = COLUMN ? icedem::column_floatation(rmass[i], rho_ice, height, x[i][axis], surface)
                                        : icedem::sphere_floatation(dimension, radius[i], x[i][axis], surface);
    if (!w.wet) continue;
    const double force = weight * w.submerged;
    f[i][axis] += force;
    fraction[i] = w.submerged / w.full;
    sums[0] += weight * w.potential;
    sums[1] += force;
    sums[2] += w.submerged;
    sums[3] += 1.0;
  }
  reduced = false;
}

// 2D particles are discs of unit depth: mass must be rho*pi*r^2 (set ... density/disc). A mass set as
// a sphere's, rho*(4/3)*pi*r^3, shows as an implied disc density m/(pi r^2) >= rho_w (the particle
// cannot float), or, with several radii, as disc densities that vary while sphere densities do not.
void FixIceBuoyancy::check_disc_masses(double rho_water)
{
  masses_checked = true;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  double local[7] = {0.0, 1e300, 1e300, 1e300, 0.0, 0.0, 0.0};    // nsink, -max/min of disc, sphere, radius
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || radius[i] <= 0.0) continue;
    const double r = radius[i];
    const double disc = rmass[i] / (icedem::kPi * r * r);
    const double sphere = rmass[i] / (4.0 / 3.0 * icedem::kPi * r * r * r);
    if (disc >= rho_water) local[0] += 1.0;
    local[1] = std::min(local[1], disc);
    local[2] = std::min(local[2], sphere);
    local[3] = std::min(local[3], r);
    local[4] = std::max(local[4], disc);
    local[5] = std::max(local[5], sphere);
    local[6] = std::max(local[6], r);
  }
  double nsink = 0.0, lo[3], hi[3];
  MPI_Allreduce(&local[0], &nsink, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[1], lo, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&local[4], hi, 3, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me != 0) return;
  if (nsink > 0.0)
    error->warning(FLERR, "{} {}: {} particle(s) have a disc density m/(pi r^2) >= rho_w = {} (up to {}), "
                   "so they cannot float; in 2d the mass must be a disc's: use 'set ... density/disc' "
                   "(read as spheres, their densities m/(4/3 pi r^3) are {} to {})",
                   STYLE, id, static_cast<bigint>(nsink), rho_water, hi[0], lo[1], hi[1]);
  else if (hi[2] > lo[2] * (1.0 + 1e-3) && hi[0] > lo[0] * (1.0 + 1e-3) && hi[1] <= lo[1] * (1.0 + 1e-9))
    error->warning(FLERR, "{} {}: particle masses look like spheres' (m/(4/3 pi r^3) = {} for every radius, "
                   "m/(pi r^2) from {} to {}); in 2d the mass must be a disc's: use 'set ... density/disc'",
                   STYLE, id, lo[1], lo[0], hi[0]);
}

double FixIceBuoyancy::compute_scalar()
{
  if (!reduced) {
    MPI_Allreduce(sums, sums_all, NSUM, MPI_DOUBLE, MPI_SUM, world);
    reduced = true;
  }
  return sums_all[0];
}

double FixIceBuoyancy::compute_vector(int n)
{
  compute_scalar();
  return sums_all[n + 1];
}

void FixIceBuoyancy::grow_arrays(int nmax)
{
  memory->grow(fraction, nmax, "ice/buoyancy:fraction");
  vector_atom = fraction;
}

void FixIceBuoyancy::copy_arrays(int i, int j, int /*delflag*/)
{
  fraction[j] = fraction[i];
}

void FixIceBuoyancy::set_arrays(int i)
{
  fraction[i] = 0.0;
}

double FixIceBuoyancy::memory_usage()
{
  return static_cast<double>(atom->nmax) * sizeof(double);
}
