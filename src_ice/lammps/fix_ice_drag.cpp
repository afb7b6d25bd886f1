/* ----------------------------------------------------------------------
   IceDEM: fix ice/drag, see fix_ice_drag.h and docs/fix_ice_drag.md
------------------------------------------------------------------------- */

#include "fix_ice_drag.h"

#include "fix_ice_energy.h"
#include "fix_ice_velocities.h"
#include "ice_cite.h"
#include "ice_dispatch.h"

#include "fix_ice_buoyancy.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include "core/buoyancy.h"
#include "core/drag.h"
#include "core/drag_particle.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *const STYLE = "Fix ice/drag";

FixIceDrag::FixIceDrag(LAMMPS *lmp, int narg, char **arg) :
    FixIceWater(lmp, narg, arg, STYLE, 6, "fix ID group ice/drag rho_w Cd level [keyword values ...]", 5)
{
  cd.parse(lmp, STYLE, "drag coefficient Cd (arg 5)", arg[4], IceParam::NONNEGATIVE);
  for (auto &c : current) c.set_constant(0.0);
  for (auto &w : wind) w.set_constant(0.0);

  const char *const comp[3] = {"x", "y", "z"};
  int iarg = 6;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    const int next = parse_water_keyword(narg, arg, iarg);
    if (next != iarg) {
      iarg = next;
    } else if (key == "current") {
      need_values(narg, arg, iarg, 3, "ux uy uz");
      for (int k = 0; k < 3; k++)
        current[k].parse(lmp, STYLE, fmt::format("current u{}", comp[k]), arg[iarg + 1 + k]);
      iarg += 4;
    } else if (key == "air") {
      need_values(narg, arg, iarg, 5, "rho_a Cd_a wx wy wz");
      air = true;
      rho_air.parse(lmp, STYLE, "air density rho_a", arg[iarg + 1], IceParam::NONNEGATIVE);
      cd_air.parse(lmp, STYLE, "air drag coefficient Cd_a", arg[iarg + 2], IceParam::NONNEGATIVE);
      for (int k = 0; k < 3; k++)
        wind[k].parse(lmp, STYLE, fmt::format("wind w{}", comp[k]), arg[iarg + 3 + k]);
      iarg += 6;
    } else if (key == "skin") {
      need_values(narg, arg, iarg, 1, "Ch");
      skin = true;
      skin_ch.parse(lmp, STYLE, "skin drag coefficient Ch", arg[iarg + 1], IceParam::NONNEGATIVE);
      iarg += 2;
    } else if (key == "rotational") {
      need_values(narg, arg, iarg, 1, "Cr");
      rotational = true;
      rot_cr.parse(lmp, STYLE, "rotational drag coefficient Cr", arg[iarg + 1], IceParam::NONNEGATIVE);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", STYLE, key);
    }
  }
  if (dimension == 2) {
    if (!current[2].is_variable() && current[2].constant() != 0.0)
      error->all(FLERR, "{}: current uz must be 0 in a 2d simulation, got {}", STYLE, current[2].constant());
    if (!wind[2].is_variable() && wind[2].constant() != 0.0)
      error->all(FLERR, "{}: wind wz must be 0 in a 2d simulation, got {}", STYLE, wind[2].constant());
  }
  if (rotational && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR, "{}: keyword rotational requires per-atom omega and torque (atom_style sphere "
               "or bpm/sphere)", STYLE);

  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  global_freq = 1;
  dynamic_group_allow = 1;
}

// the record of the velocities of the last force evaluation lets a continued or restarted run compute
// the drag of its first step from the same velocities as the uninterrupted run (see setup())
void FixIceDrag::post_constructor()
{
  velocities = FixIceVelocities::use(lmp, STYLE);
}

int FixIceDrag::setmask()
{
  return POST_FORCE;
}

void FixIceDrag::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "{} does not support run_style respa", STYLE);
  ledger = FixIceEnergy::find(lmp);
  rho_w.init(lmp);
  cd.init(lmp);
  level.init(lmp);
  for (auto &c : current) c.init(lmp);
  if (air) {
    rho_air.init(lmp);
    cd_air.init(lmp);
    for (auto &w : wind) w.init(lmp);
  }
  if (skin) skin_ch.init(lmp);
  if (rotational) rot_cr.init(lmp);

  shape.init(lmp);

  // the shape and the optional terms are chosen here, once: a scene pays only for what it enables
  const int flags = (air ? 4 : 0) + (skin ? 2 : 0) + (rotational ? 1 : 0);
  apply = ice_dispatch<4>((shape.is_column() ? 8 : 0) + flags, [](auto I) {
    constexpr int b = decltype(I)::value;
    return &FixIceDrag::apply_terms<ice_bit<3>(b), ice_bit<2>(b), ice_bit<1>(b), ice_bit<0>(b)>;
  });

  velocities = dynamic_cast<FixIceVelocities *>(modify->get_fix_by_id(FixIceVelocities::ID));
  if (!velocities)
    error->all(FLERR, "{} {}: its record of velocities (fix {}) was deleted; define the fix again", STYLE, id,
               FixIceVelocities::ID);

  // the implicit update folds in the forces already on each atom, so every force must come first
  int me = -1;
  for (int i = 0; i < modify->nfix; i++)
    if (modify->fix[i] == this) me = i;
  for (int i = me + 1; i < modify->nfix; i++) {
    Fix *other = modify->fix[i];
    if ((modify->fmask[i] & POST_FORCE) && !utils::strmatch(other->style, "^enforce2d") && comm->me == 0)
      error->warning(FLERR, "{} {}: fix {} ({}) adds forces after it; define {} after every other force "
                     "fix (gravity, ice/buoyancy, ...) so its implicit update sees all forces",
                     STYLE, id, other->id, other->style, id);
  }
}

// buoyancy and drag on the same atoms describe one body: their shapes must agree (checked at setup,
// when every fix has looked up its variables)
void FixIceDrag::check_shape_matches_buoyancy()
{
  const int *mask = atom->mask;
  for (auto *fix : modify->get_fix_by_style("^ice/buoyancy$")) {
    auto *buoy = dynamic_cast<FixIceBuoyancy *>(fix);
    if (!buoy || buoy->particle_shape().same_as(lmp, shape)) continue;
    int mine = 0, any = 0;
    for (int i = 0; i < atom->nlocal && !mine; i++)
      if ((mask[i] & groupbit) && (mask[i] & fix->groupbit)) mine = 1;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR, "{} {}: keyword shape ({}) differs from that of fix ice/buoyancy {} ({}) on the same "
                 "atoms; give both fixes the same shape", STYLE, id, shape.describe(lmp), fix->id,
                 buoy->particle_shape().describe(lmp));
  }
}

FixIceDrag::Params FixIceDrag::evaluate() const
{
  Params p{};
  p.rho = rho_w.value(lmp);
  p.cd = cd.value(lmp);
  p.level = level.value(lmp);
  for (int k = 0; k < 3; k++) p.u[k] = current[k].value(lmp);
  if (air) {
    p.rho_a = rho_air.value(lmp);
    p.cd_a = cd_air.value(lmp);
    for (int k = 0; k < 3; k++) p.wind[k] = wind[k].value(lmp);
  }
  p.ch = skin ? skin_ch.value(lmp) : 0.0;
  p.cr = rotational ? rot_cr.value(lmp) : 0.0;
  if (shape.is_column()) {
    p.height = shape.height(lmp);
    p.rho_ice = shape.rho_ice(lmp);
  }
  // in 2d nothing moves along z: a variable must give 0 there, as a constant must
  if (dimension == 2 && (p.u[2] != 0.0 || p.wind[2] != 0.0)) {
    const bool cur = p.u[2] != 0.0;
    error->all(FLERR, "{}: {} must be 0 in a 2d simulation, got {} (variable {})", STYLE,
               cur ? "current uz" : "wind wz", cur ? p.u[2] : p.wind[2],
               (cur ? current[2] : wind[2]).text().substr(2));
  }
  return p;
}

// setup: the force of this step applies for one half kick only (v_n -> v_n+1/2), computed from v_n,
// unless the run continues the last evaluation (run continued, or restart): then it is computed as that
// evaluation did, from v_n-1/2 for two half kicks, and so equals the force of the uninterrupted run
void FixIceDrag::setup(int /*vflag*/)
{
  check_shape_matches_buoyancy();
  (this->*apply)(true);
}

// post_force: v holds v_n-1/2; the force acts in two half kicks, v_n+1/2 = v_n-1/2 + dt F/m
void FixIceDrag::post_force(int /*vflag*/)
{
  (this->*apply)(false);
}

template <bool COLUMN, bool AIR, bool SKIN, bool ROT>
void FixIceDrag::apply_terms(bool setup)
{
  const Params p = evaluate();
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double ftm2v = force->ftm2v;
  const int ncomp = dimension == 3 ? 3 : 2;    // in-plane velocity components

  total[0] = total[1] = total[2] = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || rmass[i] <= 0.0 || (!COLUMN && radius[i] <= 0.0)) continue;
    // the velocities this force is computed from, and the kick it is computed for
    const double *vi = v[i];
    const double *wi = ROT ? omega[i] : nullptr;
    double dt_kick = update->dt;
    if (setup) {
      if (const double *saved = velocities->resumed(i)) {
        vi = saved;
        wi = saved + 3;
      } else {
        dt_kick = 0.5 * update->dt;
      }
    }
    const double r = radius[i], m = rmass[i];
    const auto w = icedem::wetted_particle<COLUMN>(dimension, r, m, p.rho_ice, p.height, x[i][axis], p.level);

    icedem::DragRates rt;
    if (w.h > 0.0) {
      if (p.cd > 0.0) icedem::add_form_drag(rt, w, vi, ncomp, axis, p.u, p.rho, p.cd, w.h);
      if (SKIN && p.ch > 0.0) icedem::add_skin_drag(rt, w, vi, ncomp, axis, p.u, p.rho, p.ch);
    }
    if (AIR && w.h < w.extent && p.cd_a > 0.0 && p.rho_a > 0.0)
      icedem::add_form_drag(rt, w, vi, ncomp, axis, p.wind, p.rho_a, p.cd_a, w.extent - w.h);

    const double dt_over_m = dt_kick * ftm2v / m;
    double fdrag[3] = {0.0, 0.0, 0.0}, tdrag[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < ncomp; k++) {
      if (rt.g[k] == 0.0) continue;
      const double fd = icedem::implicit_drag(vi[k], f[i][k], rt.g[k], rt.s[k], dt_over_m);
      f[i][k] += fd;
      total[k] += fd;
      fdrag[k] = fd;
    }
    if (ROT && w.h > 0.0 && p.cr > 0.0 && r > 0.0)
      icedem::add_rotational_drag(w, p.rho, p.cr, m, dt_kick * ftm2v, wi, torque[i], tdrag);
    if (ledger) {    // the drag's force and torque on i (compute ice/energy)
      const icedem::Vec3 fv = icedem::from_array(fdrag), tv = icedem::from_array(tdrag);
      if (setup) ledger->add_setup_work(FixIceEnergy::WORK_DRAG, i, fv, tv);
      else ledger->add_work(FixIceEnergy::WORK_DRAG, i, fv, tv);
    }
  }
  reduced = false;
}

double FixIceDrag::compute_vector(int n)
{
  if (!reduced) {
    MPI_Allreduce(total, total_all, 3, MPI_DOUBLE, MPI_SUM, world);
    reduced = true;
  }
  return total_all[n];
}
