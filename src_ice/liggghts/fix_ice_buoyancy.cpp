/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/buoyancy, see fix_ice_buoyancy.h
------------------------------------------------------------------------- */

#include "fix_ice_buoyancy.h"

#include "atom.h"
#include "comm.h"
#include "fix_gravity.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "core/buoyancy.h"
#include "core/timestep.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace icedem_liggghts;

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
      dtcheck = logical(lmp, STYLE, "keyword dtcheck", arg[iarg + 1]);
      iarg += 2;
    } else {
      fail(lmp, FLERR, "{}: unknown keyword '{}'", STYLE, key);
    }
  }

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
  atom->add_callback(0);    // 0: grow (Atom::GROW in current LAMMPS)
  for (int i = 0; i < atom->nmax; i++) fraction[i] = 0.0;
}

FixIceBuoyancy::~FixIceBuoyancy()
{
  atom->delete_callback(id, 0);
  memory->destroy(fraction);
}

int FixIceBuoyancy::setmask()
{
  return POST_FORCE | MIN_POST_FORCE | THERMO_ENERGY;
}

void FixIceBuoyancy::init()
{
  refuse_respa();
  rho_w.init(lmp);
  level.init(lmp);
  if (gravity.is_set()) gravity.init(lmp);
  shape.init(lmp);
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

void FixIceBuoyancy::min_post_force(int vflag)
{
  post_force(vflag);
}

// g is the keyword g, or else that of fix gravity, or else DEFAULT_G with a warning (as in LAMMPS)
void FixIceBuoyancy::resolve_gravity()
{
  gravity_fix = nullptr;
  const char *const axis_name = axis == 1 ? "y" : "z";
  double g_first = 0.0;
  for (Fix *fix : fixes_of_style(modify, "gravity")) {
    auto *grav = static_cast<FixGravity *>(fix);
    double vec[3];
    grav->get_gravity(vec);
    const double g = -vec[axis];
    double horizontal = 0.0;
    for (int k = 0; k < 3; k++)
      if (k != axis) horizontal = std::max(horizontal, std::fabs(vec[k]));
    if (!std::isfinite(g) || !(g > 0.0) || horizontal > 1e-9 * std::fabs(g))
      fail(lmp, FLERR, "{} {}: fix gravity {} accelerates along ({}, {}, {}), not along -{}; buoyancy acts "
           "along axis {}: point fix gravity along -{}, or give keyword g", STYLE, id, fix->id, vec[0], vec[1],
           vec[2], axis_name, axis_name, axis_name);
    if (gravity_fix && g != g_first)
      fail(lmp, FLERR, "{} {}: fix gravity {} and fix gravity {} give different g ({} and {}); give keyword g",
           STYLE, id, gravity_fix->id, fix->id, g_first, g);
    if (!gravity_fix) {
      gravity_fix = grav;
      g_first = g;
    }
  }
  if (gravity_fix && gravity.is_set()) {
    const double g_key = gravity.value(lmp);
    if (std::fabs(g_key - g_first) > 1e-12 * std::fabs(g_first))
      fail(lmp, FLERR, "{} {}: keyword g = {} differs from g = {} of fix gravity {}; give the same value, or "
           "leave out keyword g (the fix then takes g from fix gravity)", STYLE, id, g_key, g_first,
           gravity_fix->id);
  }
  if (!gravity_fix && !gravity.is_set() && !warned_default_g) {
    warned_default_g = true;
    if (comm->me == 0)
      warn(lmp, FLERR, "{} {}: no fix gravity and no keyword g: using g = {} m/s^2", STYLE, id, DEFAULT_G);
  }
}

double FixIceBuoyancy::current_g() const
{
  if (gravity.is_set()) return gravity.value(lmp);
  if (!gravity_fix) return DEFAULT_G;
  double vec[3];
  gravity_fix->get_gravity(vec);
  return -vec[axis];
}

void FixIceBuoyancy::post_force(int /*vflag*/)
{
  if (dtcheck && update->whichflag == 1 && update->dt != dt_checked) check_heave_step();
  apply_force();
}

// the heave limit critical_step(k/m, 0), k = rho_w g A_w (core/timestep.h), over all ranks
void FixIceBuoyancy::check_heave_step()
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
  if (update->dt > dtc)
    fail(lmp, FLERR, "{} {}: timestep {:.10g} exceeds the critical heave step {:.10g} (ratio {:.4f}): 2/omega "
         "with omega^2 = rho_w g A_w / m for the stiffest particle (A_w its largest water-plane area); reduce "
         "the timestep or use the fix keyword 'dtcheck no'", STYLE, id, update->dt, dtc, update->dt / dtc);
  dt_checked = update->dt;
}

void FixIceBuoyancy::apply_force()
{
  const double rho = rho_w.value(lmp);
  const double surface = level.value(lmp);
  const double g = current_g();
  const bool column = shape.is_column();
  const double height = column ? shape.height(lmp) : 0.0;
  const double rho_ice = column ? shape.rho_ice(lmp) : 0.0;
  if (!column && dimension == 2 && !masses_checked) check_disc_masses(rho);

  double **x = atom->x;
  double **f = atom->f;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const double weight = rho * g;

  std::fill(sums, sums + NSUM, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    fraction[i] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    if ((column ? rmass[i] : radius[i]) <= 0.0) continue;
    const icedem::Floatation w = column ? icedem::column_floatation(rmass[i], rho_ice, height, x[i][axis], surface)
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

// 2D particles are discs of unit depth: mass must be rho*pi*r^2. LIGGGHTS has no 'set density/disc',
// so a mass set from a density is a sphere's; it shows as a disc density m/(pi r^2) >= rho_w.
void FixIceBuoyancy::check_disc_masses(double rho_water)
{
  masses_checked = true;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  double local[2] = {0.0, 0.0};    // sinking particles, largest disc density
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || radius[i] <= 0.0) continue;
    const double disc = rmass[i] / (icedem::kPi * radius[i] * radius[i]);
    if (disc >= rho_water) local[0] += 1.0;
    local[1] = std::max(local[1], disc);
  }
  double nsink = 0.0, highest = 0.0;
  MPI_Allreduce(&local[0], &nsink, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[1], &highest, 1, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0 && nsink > 0.0)
    warn(lmp, FLERR, "{} {}: {} particle(s) have a disc density m/(pi r^2) >= rho_w = {} (up to {}), so they "
         "cannot float; in 2d the mass must be a disc's: 'set atom ... mass' with rho pi r^2 (LIGGGHTS has no "
         "'set density/disc')", STYLE, id, static_cast<long>(nsink), rho_water, highest);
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
