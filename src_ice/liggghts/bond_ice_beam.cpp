/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: bond_style ice/beam, see bond_ice_beam.h.

   Engine bookkeeping only, as in the LAMMPS adapter: the per-bond reference
   state lives in a fix ICE/STORE (one row of NV doubles per bond slot of
   each atom), bondlist entries are mapped to slots when the list changes,
   each pair is ordered by atom ID, and one bond is evaluated by the shared
   kernel (lammps/bond_ice_beam_kernel.h, core/beam.h).
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"

#include "fix_ice_beam_breaks.h"
#include "fix_ice_orient.h"
#include "fix_ice_store.h"
#include "fix_ice_velocities.h"
#include "ice_compat.h"
#include "ice_private_access.h"
#include "lammps/bond_ice_beam_kernel.h"

#include "core/beam_stability.h"
#include "core/timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using icedem::Vec3;
using icedem_liggghts::fail;
using icedem_liggghts::fail_one;

namespace {
constexpr const char *STORE_ID = "ICE_BEAM_STATE";
}    // namespace

BondIceBeam::BondIceBeam(LAMMPS *lmp) : Bond(lmp)
{
  icedem_liggghts::require_si_units(lmp, STYLE);
  writedata = 1;
}

BondIceBeam::~BondIceBeam()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(sigma_t);
    memory->destroy(tau_s);
    memory->destroy(zeta);
    memory->destroy(section_kind);
    memory->destroy(sec_a);
    memory->destroy(sec_b);
  }
  memory->destroy(rotm);
}

void BondIceBeam::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(setflag, np1, "bond:setflag");
  memory->create(E, np1, "bond:E");
  memory->create(nu, np1, "bond:nu");
  memory->create(sigma_t, np1, "bond:sigma_t");
  memory->create(tau_s, np1, "bond:tau_s");
  memory->create(zeta, np1, "bond:zeta");
  memory->create(section_kind, np1, "bond:section_kind");
  memory->create(sec_a, np1, "bond:sec_a");
  memory->create(sec_b, np1, "bond:sec_b");
  for (int i = 0; i < np1; i++) {
    setflag[i] = 0;
    E[i] = nu[i] = sigma_t[i] = tau_s[i] = zeta[i] = sec_a[i] = sec_b[i] = 0.0;
    section_kind[i] = SECTION_MIN_RADIUS;
  }
}

/* ---------------------------------------------------------------------- */

void BondIceBeam::settings(int narg, char **arg)
{
  int iarg = 0;
  auto need = [&](int n, const char *what) {
    if (iarg + n >= narg) fail(lmp, FLERR, "{}: keyword '{}' needs {} value(s): {}", STYLE, arg[iarg], n, what);
  };
  auto flag = [&](const char *key) {
    need(1, "yes or no");
    const bool v = icedem_liggghts::logical(lmp, STYLE, std::string("keyword ") + key, arg[iarg + 1]);
    iarg += 2;
    return v ? 1 : 0;
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "break") break_flag = flag("break");
    else if (key == "timoshenko") timoshenko_flag = flag("timoshenko");
    else if (key == "dtcheck") dtcheck_flag = flag("dtcheck");
    else if (key == "simd") {
      if (flag("simd"))
        fail(lmp, FLERR, "{}: 'simd yes' is not available in LIGGGHTS (one baseline loop, docs/liggghts.md); "
             "use 'simd no'", STYLE);
    } else if (key == "inertia") {
      need(1, "sphere or disc");
      const std::string v = arg[iarg + 1];
      if (v == "sphere") inertia_kind = INERTIA_SPHERE;
      else if (v == "disc") inertia_kind = INERTIA_DISC;
      else fail(lmp, FLERR, "{}: inertia must be 'sphere' or 'disc', got '{}'", STYLE, v);
      iarg += 2;
    } else if (key == "up") {
      need(3, "ux uy uz");
      for (int k = 0; k < 3; k++)
        up[k] = icedem_liggghts::number(lmp, STYLE, icedem_liggghts::format("keyword up value {}", k + 1),
                                        arg[iarg + 1 + k]);
      const double n = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
      if (n <= 0.0) fail(lmp, FLERR, "{}: the 'up' vector must not be zero", STYLE);
      for (double &u : up) u /= n;
      iarg += 4;
    } else {
      fail(lmp, FLERR, "{}: unknown keyword '{}' (expected break, timoshenko, dtcheck, simd, inertia or up)",
           STYLE, key);
    }
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T E nu sigma_t tau_s zeta [section circle R | section rect W H]
------------------------------------------------------------------------- */

void BondIceBeam::coeff(int narg, char **arg)
{
  if (narg < 6)
    fail(lmp, FLERR, "{}: bond_coeff needs 6 arguments 'T E nu sigma_t tau_s zeta' [section ...], got {}",
         STYLE, narg);
  if (!allocated) allocate();
  int ilo, ihi;
  force->bounds(arg[0], atom->nbondtypes, ilo, ihi);
  auto value = [&](int k, const char *name) {
    return icedem_liggghts::number(lmp, STYLE, icedem_liggghts::format("{} (bond_coeff {} arg {})", name, arg[0], k + 1),
                                   arg[k]);
  };
  const double E_one = value(1, "Young's modulus E");
  const double nu_one = value(2, "Poisson ratio nu");
  const double st_one = value(3, "tensile strength sigma_t");
  const double ts_one = value(4, "shear strength tau_s");
  const double z_one = value(5, "damping ratio zeta");
  if (E_one <= 0.0) fail(lmp, FLERR, "{}: Young's modulus E must be > 0, got {} (bond_coeff {} arg 2)", STYLE, E_one, arg[0]);
  if (nu_one <= -1.0 || nu_one >= 0.5)
    fail(lmp, FLERR, "{}: Poisson ratio nu must lie in (-1, 0.5), got {} (bond_coeff {} arg 3)", STYLE, nu_one, arg[0]);
  if (st_one <= 0.0)
    fail(lmp, FLERR, "{}: tensile strength sigma_t must be > 0, got {} (bond_coeff {} arg 4)", STYLE, st_one, arg[0]);
  if (ts_one <= 0.0)
    fail(lmp, FLERR, "{}: shear strength tau_s must be > 0, got {} (bond_coeff {} arg 5)", STYLE, ts_one, arg[0]);
  if (z_one < 0.0)
    fail(lmp, FLERR, "{}: damping ratio zeta must be >= 0, got {} (bond_coeff {} arg 6)", STYLE, z_one, arg[0]);

  int kind = SECTION_MIN_RADIUS;
  double a = 0.0, b = 0.0;
  int iarg = 6;
  while (iarg < narg) {
    if (std::strcmp(arg[iarg], "section") != 0)
      fail(lmp, FLERR, "{}: unknown bond_coeff keyword '{}' (expected 'section')", STYLE, arg[iarg]);
    const std::string shape = iarg + 1 < narg ? arg[iarg + 1] : "";
    if (shape == "circle" && iarg + 2 < narg) {
      kind = SECTION_CIRCLE;
      a = icedem_liggghts::number(lmp, STYLE, "section circle radius R", arg[iarg + 2]);
      if (a <= 0.0) fail(lmp, FLERR, "{}: section circle radius must be > 0, got {}", STYLE, a);
      iarg += 3;
    } else if (shape == "rect" && iarg + 3 < narg) {
      kind = SECTION_RECT;
      a = icedem_liggghts::number(lmp, STYLE, "section rect width W", arg[iarg + 2]);
      b = icedem_liggghts::number(lmp, STYLE, "section rect height H", arg[iarg + 3]);
      if (a <= 0.0 || b <= 0.0) fail(lmp, FLERR, "{}: section rect W and H must be > 0, got {} {}", STYLE, a, b);
      iarg += 4;
    } else {
      fail(lmp, FLERR, "{}: section must be 'circle R' or 'rect W H'", STYLE);
    }
  }
  for (int i = ilo; i <= ihi; i++) {
    E[i] = E_one;
    nu[i] = nu_one;
    sigma_t[i] = st_one;
    tau_s[i] = ts_one;
    zeta[i] = z_one;
    section_kind[i] = kind;
    sec_a[i] = a;
    sec_b[i] = b;
    setflag[i] = 1;
  }
  if (ihi < ilo) fail(lmp, FLERR, "{}: bond_coeff {} matches no bond type", STYLE, arg[0]);
}

/* ---------------------------------------------------------------------- */

void BondIceBeam::init_style()
{
  icedem_liggghts::require_si_units(lmp, STYLE);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag || !atom->molecular)
    fail(lmp, FLERR, "{} requires radius, mass, angular velocity, torque and bonds (atom_style hybrid sphere "
         "bond, docs/liggghts.md)", STYLE);
  const std::vector<Fix *> orienters = icedem_liggghts::fixes_of_style(modify, FixIceOrient::STYLE);
  if (orienters.size() != 1)
    fail(lmp, FLERR, "{} needs the particles' orientations: define exactly one 'fix ID all {}' (found {})",
         STYLE, FixIceOrient::STYLE, static_cast<int>(orienters.size()));
  orient = dynamic_cast<FixIceOrient *>(orienters[0]);
  if (break_flag && force->newton_bond)
    fail(lmp, FLERR, "{} with 'break yes' requires newton_bond off (newton on off): both owners of a bond "
         "must see it break", STYLE);
  dim3 = domain->dimension == 3 ? 1 : 0;
  if (inertia_kind == INERTIA_DEFAULT) inertia_factor = dim3 ? icedem::kSphereInertia : icedem::kDiscInertia;
  else inertia_factor = inertia_kind == INERTIA_SPHERE ? icedem::kSphereInertia : icedem::kDiscInertia;
  dt_inertia_factor = inertia_kind == INERTIA_DEFAULT ? icedem::kSphereInertia : inertia_factor;

  damp_flag = 0;
  for (int t = 1; t <= atom->nbondtypes; t++)
    if (zeta[t] > 0.0) damp_flag = 1;
  if (damp_flag && !comm->ghost_velocity)
    fail(lmp, FLERR, "{} with damping (zeta > 0) requires ghost velocities: add 'communicate single vel yes'",
         STYLE);

  const int width = (atom->bond_per_atom > 0 ? atom->bond_per_atom : 1) * NV;
  Fix *fix = modify->find_fix_id(STORE_ID);
  if (!fix) {
    std::string id = STORE_ID, group = "all", style = FixIceStore::STYLE, w = std::to_string(width);
    char *args[4] = {&id[0], &group[0], &style[0], &w[0]};
    modify->add_fix(4, args);
    fix = modify->find_fix_id(STORE_ID);
  }
  store = dynamic_cast<FixIceStore *>(fix);
  if (!store) fail(lmp, FLERR, "{}: fix {} exists but is not {}", STYLE, STORE_ID, FixIceStore::STYLE);
  if (store->width() != width)
    fail(lmp, FLERR, "{}: fix {} holds {} values per atom, this run needs {}", STYLE, STORE_ID, store->width(), width);
  velocities = damp_flag ? FixIceVelocities::use(lmp, STYLE) : nullptr;
  breaks.clear();
  for (Fix *f : icedem_liggghts::fixes_of_style(modify, FixIceBeamBreaks::STYLE))
    breaks.push_back(dynamic_cast<FixIceBeamBreaks *>(f));
  if (update->whichflag == 1) check_orientation_integration();
  slots.invalidate();
  dt_checked = 0.0;
  refresh_constants = true;
}

/* ---------------------------------------------------------------------- */

void BondIceBeam::compute(int eflag, int vflag)
{
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = eflag_either = eflag_global = eflag_atom = vflag_either = vflag_global = vflag_atom = 0;
  // a bond broken here keeps its entry with type 0; once its atoms part, only the partial builder
  // (which skips type <= 0) can rebuild the list
  if (break_flag) icedem_liggghts::use_partial_bond_list(neighbor);
  map_slots();
  if (update->setupflag) {
    check_ghost_cutoff();
    // slots found holding another bond's state (a bond list reordered) were set up afresh
    long long mine = slots.take_resets(), all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_LONG_LONG, MPI_SUM, world);
    if (all > 0 && comm->me == 0)
      error->warning(FLERR, icedem_liggghts::format("{}: {} bond slots held the state of another bond (a bond "
                                                    "list reordered); those bonds took a new reference state",
                                                    STYLE, all).c_str());
  }
  if (dtcheck_flag && update->whichflag == 1 && update->dt != dt_checked) check_time_step();
  double **v = atom->v, **omega = atom->omega;
  if (velocities && update->setupflag) velocities->setup_velocities(v, omega);
  if (dim3) {
    if (damp_flag) break_flag ? eval<1, 1, 1>(v, omega) : eval<1, 0, 1>(v, omega);
    else break_flag ? eval<1, 1, 0>(v, omega) : eval<1, 0, 0>(v, omega);
  } else {
    if (damp_flag) break_flag ? eval<0, 1, 1>(v, omega) : eval<0, 0, 1>(v, omega);
    else break_flag ? eval<0, 1, 0>(v, omega) : eval<0, 0, 0>(v, omega);
  }
}

template <int DIM3, int BREAK, int DAMP> void BondIceBeam::eval(double **v, double **omega)
{
  int **bl = neighbor->bondlist;
  const int nb = neighbor->nbondlist, nlocal = atom->nlocal;
  const int *tag = atom->tag;
  double **x = atom->x, **f = atom->f, **torque = atom->torque, **quat = orient->quat();
  double **frame = quat, **vals = store->values;
  const int *slot = slots.slots();
  if (DIM3) {
    // rotation matrix of every owned and ghost atom, once per step (an atom has several bonds)
    const int nall = nlocal + atom->nghost;
    if (nall > maxrot) {
      maxrot = atom->nmax > nall ? atom->nmax : nall;
      memory->destroy(rotm);
      memory->create(rotm, maxrot, 9, "bond:rotm");
    }
    for (int k = 0; k < nall; k++) {
      const icedem::Rot3 r = icedem::rotation_matrix(icedem::quat_from_array(quat[k]));
      std::memcpy(rotm[k], r.m, 9 * sizeof(double));
    }
    frame = rotm;
  }
  for (int n = 0; n < nb; n++) {
    const int type = bl[n][2];
    if (type <= 0) continue;
    const int i = bl[n][0], j = bl[n][1];
    const double *s = &vals[i][slot[n] * NV];
    const bool i_first = tag[i] < tag[j];
    const int a = i_first ? i : j, b = i_first ? j : i;
    const bool iso = !DIM3 || section_kind[type] != SECTION_RECT || sec_a[type] == sec_b[type];
    IceBeamKernel::Eval e;
    IceBeamKernel::evaluate<DIM3, DAMP, BREAK>(s, x[a], x[b], frame[a], frame[b], v[a], v[b], omega[a], omega[b],
                                              iso, e, evflag && eflag_either);
    if (BREAK) {
      const double ratio = icedem::failure_ratio(e.stress, 1.0 / sigma_t[type], 1.0 / tau_s[type]);
      if (icedem::beam_breaks(ratio)) {
        break_bond(n, ratio);
        continue;
      }
    }
    const double sgn = i_first ? 1.0 : -1.0;
    const double fi[3] = {sgn * e.f1[0], sgn * e.f1[1], sgn * e.f1[2]};
    const double *tqi = i_first ? e.tq1 : e.tq2, *tqj = i_first ? e.tq2 : e.tq1;
    for (int c = 0; c < 3; c++) {
      f[i][c] += fi[c];
      torque[i][c] += tqi[c];
    }
    if (force->newton_bond || j < nlocal)
      for (int c = 0; c < 3; c++) {
        f[j][c] -= fi[c];
        torque[j][c] += tqj[c];
      }
    if (evflag) {
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      tally(i, j, nlocal, e.energy, fi, del);
    }
  }
}

/* ----------------------------------------------------------------------
   energy and virial of one bond with a non-central force fi on i (LIGGGHTS's
   Bond has no ev_tally_xyz): W_ab = del_a f_b, halved where the bond is
   computed by both owners (newton_bond off, j a ghost)
------------------------------------------------------------------------- */

void BondIceBeam::tally(int i, int j, int nlocal, double ebond, const double *fi, const double *del)
{
  const bool both = force->newton_bond || (i < nlocal && j < nlocal);
  const double share = both ? 1.0 : 0.5;
  const double w[6] = {del[0] * fi[0], del[1] * fi[1], del[2] * fi[2],
                       del[0] * fi[1], del[0] * fi[2], del[1] * fi[2]};
  if (eflag_global) energy += share * ebond;
  if (vflag_global)
    for (int c = 0; c < 6; c++) virial[c] += share * w[c];
  for (int k : {i, j}) {
    if (!(force->newton_bond || k < nlocal)) continue;
    if (eflag_atom) eatom[k] += 0.5 * ebond;
    if (vflag_atom)
      for (int c = 0; c < 6; c++) vatom[k][c] += 0.5 * w[c];
  }
}

/* ---------------------------------------------------------------------- */

double BondIceBeam::equilibrium_distance(int /*type*/)
{
  double rmax = 0.0;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      double r = (store && store->values) ? store->values[i][m * NV + R0] : 0.0;
      if (r == 0.0) {
        const int j = domain->closest_image(i, atom->map(atom->bond_atom[i][m]));
        if (j < 0) continue;
        r = std::sqrt((x[i][0] - x[j][0]) * (x[i][0] - x[j][0]) + (x[i][1] - x[j][1]) * (x[i][1] - x[j][1]) +
                      (x[i][2] - x[j][2]) * (x[i][2] - x[j][2]));
      }
      rmax = std::fmax(rmax, r);
    }
  double all = 0.0;
  MPI_Allreduce(&rmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all / 1.5;    // Comm multiplies the bond cutoff estimate by 1.5
}

// restart: settings, then the per-type coefficients (the per-bond state is in fix ICE_BEAM_STATE)
void BondIceBeam::write_restart(FILE *fp)
{
  const int flags[4] = {break_flag, timoshenko_flag, dtcheck_flag, inertia_kind};
  fwrite(flags, sizeof(int), 4, fp);
  fwrite(up, sizeof(double), 3, fp);
  const int nt = atom->nbondtypes;
  for (double *p : {E, nu, sigma_t, tau_s, zeta, sec_a, sec_b}) fwrite(&p[1], sizeof(double), nt, fp);
  fwrite(&section_kind[1], sizeof(int), nt, fp);
}

void BondIceBeam::read_restart(FILE *fp)
{
  allocate();
  const int nt = atom->nbondtypes;
  int flags[4] = {0, 0, 0, 0};
  auto get = [&](void *p, size_t size, int count) {
    if (comm->me == 0 && fread(p, size, count, fp) != static_cast<size_t>(count))
      fail_one(lmp, FLERR, "{}: restart file ends early", STYLE);
  };
  get(flags, sizeof(int), 4);
  get(up, sizeof(double), 3);
  for (double *p : {E, nu, sigma_t, tau_s, zeta, sec_a, sec_b}) get(&p[1], sizeof(double), nt);
  get(&section_kind[1], sizeof(int), nt);
  MPI_Bcast(flags, 4, MPI_INT, 0, world);
  MPI_Bcast(up, 3, MPI_DOUBLE, 0, world);
  for (double *p : {E, nu, sigma_t, tau_s, zeta, sec_a, sec_b}) MPI_Bcast(&p[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&section_kind[1], nt, MPI_INT, 0, world);
  break_flag = flags[0], timoshenko_flag = flags[1], dtcheck_flag = flags[2], inertia_kind = flags[3];
  for (int i = 1; i <= nt; i++) setflag[i] = 1;
}

void BondIceBeam::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    std::fprintf(fp, "%d %.17g %.17g %.17g %.17g %.17g", i, E[i], nu[i], sigma_t[i], tau_s[i], zeta[i]);
    if (section_kind[i] == SECTION_CIRCLE) std::fprintf(fp, " section circle %.17g", sec_a[i]);
    else if (section_kind[i] == SECTION_RECT) std::fprintf(fp, " section rect %.17g %.17g", sec_a[i], sec_b[i]);
    std::fprintf(fp, "\n");
  }
}

// the axial part only: energy 1/2 k_a (r - L0)^2, fforce = -k_a (r - L0)/r
double BondIceBeam::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0 || !store) return 0.0;
  const double *s = IceBeamSlotState<int>::state_of(bonds(), i, j, type);
  if (!s) return 0.0;
  const double r = std::sqrt(rsq), du = r - s[R0];
  fforce = r > 0.0 ? -s[KA] * du / r : 0.0;
  return 0.5 * s[KA] * du * du;
}
