/* ----------------------------------------------------------------------
   IceDEM: bond_style ice/beam, see bond_ice_beam.h and docs/bond_ice_beam.md.

   The physics is in core/beam.h. This file: settings, coefficients, init,
   restart and data files. The per-bond slot state is IceBeamSlotState
   (ice_beam_slot_state.h, shared with the LIGGGHTS adapter), its engine side
   in bond_ice_beam_slots.cpp,
   the force loop in bond_ice_beam_kernel.cpp, the checks of a run (frame
   integration, time step) in bond_ice_beam_checks.cpp.
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"
#include "bond_ice_beam_kernel.h"

#include "core/beam.h"
#include "fix_ice_store.h"
#include "fix_ice_energy.h"
#include "fix_ice_velocities.h"
#include "ice_cite.h"
#include "ice_param.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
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

static const char *const STYLE = "Bond style ice/beam";

namespace {
constexpr const char *STORE_ID = "ICE_BEAM_STATE";

}    // namespace

/* ---------------------------------------------------------------------- */

BondIceBeam::BondIceBeam(LAMMPS *_lmp) : Bond(_lmp)
{
  IceInput::require_si_units(lmp, STYLE);
  IceCite::add(lmp, IceCite::BEAM);
  partial_flag = 1;    // broken bonds keep their slot with bond type 0; neighbor skips them
  writedata = 1;
  born_matrix_enable = 0;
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
  memory->destroy(inv_sigma_t);
  memory->destroy(inv_tau_s);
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

/* ----------------------------------------------------------------------
   bond_style ice/beam keywords
------------------------------------------------------------------------- */

void BondIceBeam::settings(int narg, char **arg)
{
  int iarg = 0;
  auto need = [&](int n, const char *what) {
    if (iarg + n >= narg)
      error->all(FLERR, "Bond style ice/beam: keyword '{}' needs {} value(s): {}", arg[iarg], n, what);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "break") {
      need(1, "yes or no");
      break_flag = IceInput::logical(lmp, STYLE, "keyword break", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "timoshenko") {
      need(1, "yes or no");
      timoshenko_flag = IceInput::logical(lmp, STYLE, "keyword timoshenko", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "dtcheck") {
      need(1, "yes or no");
      dtcheck_flag = IceInput::logical(lmp, STYLE, "keyword dtcheck", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "simd") {
      need(1, "yes or no");
      simd_flag = IceInput::logical(lmp, STYLE, "keyword simd", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "inertia") {
      need(1, "sphere or disc");
      const std::string v = arg[iarg + 1];
      if (v == "sphere") inertia_kind = INERTIA_SPHERE;
      else if (v == "disc") inertia_kind = INERTIA_DISC;
      else
        error->all(FLERR, "Bond style ice/beam: inertia must be 'sphere' or 'disc', got '{}'", v);
      iarg += 2;
    } else if (key == "up") {
      need(3, "ux uy uz");
      for (int k = 0; k < 3; k++)
        up[k] = IceInput::number(lmp, STYLE, fmt::format("keyword up value {}", k + 1), arg[iarg + 1 + k]);
      const double n = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
      if (n <= 0.0) error->all(FLERR, "Bond style ice/beam: the 'up' vector must not be zero");
      for (double &u : up) u /= n;
      iarg += 4;
    } else {
      error->all(FLERR,
                 "Bond style ice/beam: unknown keyword '{}' (expected break, timoshenko, dtcheck, "
                 "simd, inertia or up)",
                 key);
    }
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T E nu sigma_t tau_s zeta [section circle R | section rect W H]
------------------------------------------------------------------------- */

void BondIceBeam::coeff(int narg, char **arg)
{
  if (narg < 6)
    error->all(FLERR,
               "Bond style ice/beam: bond_coeff needs 6 arguments 'T E nu sigma_t tau_s zeta' "
               "[section ...], got {}",
               narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  auto value = [&](int k, const char *name) {
    return IceInput::number(lmp, STYLE, fmt::format("{} (bond_coeff {} arg {})", name, arg[0], k + 1), arg[k]);
  };
  const double E_one = value(1, "Young's modulus E");
  const double nu_one = value(2, "Poisson ratio nu");
  const double st_one = value(3, "tensile strength sigma_t");
  const double ts_one = value(4, "shear strength tau_s");
  const double z_one = value(5, "damping ratio zeta");
  if (E_one <= 0.0)
    error->all(FLERR, "Bond style ice/beam: Young's modulus E must be > 0, got {} (bond_coeff {} arg 2)",
               E_one, arg[0]);
  if (nu_one <= -1.0 || nu_one >= 0.5)
    error->all(FLERR,
               "Bond style ice/beam: Poisson ratio nu must lie in (-1, 0.5), got {} (bond_coeff {} arg 3)",
               nu_one, arg[0]);
  if (st_one <= 0.0)
    error->all(FLERR,
               "Bond style ice/beam: tensile strength sigma_t must be > 0, got {} (bond_coeff {} arg 4)",
               st_one, arg[0]);
  if (ts_one <= 0.0)
    error->all(FLERR,
               "Bond style ice/beam: shear strength tau_s must be > 0, got {} (bond_coeff {} arg 5)",
               ts_one, arg[0]);
  if (z_one < 0.0)
    error->all(FLERR, "Bond style ice/beam: damping ratio zeta must be >= 0, got {} (bond_coeff {} arg 6)",
               z_one, arg[0]);

  int kind = SECTION_MIN_RADIUS;
  double a = 0.0, b = 0.0;
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "section") != 0)
      error->all(FLERR, "Bond style ice/beam: unknown bond_coeff keyword '{}' (expected 'section')",
                 arg[iarg]);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Bond style ice/beam: 'section' needs 'circle R' or 'rect W H'");
    const std::string shape = arg[iarg + 1];
    if (shape == "circle") {
      if (iarg + 2 >= narg) error->all(FLERR, "Bond style ice/beam: 'section circle' needs a radius R");
      kind = SECTION_CIRCLE;
      a = IceInput::number(lmp, STYLE, "section circle radius R", arg[iarg + 2]);
      if (a <= 0.0) error->all(FLERR, "Bond style ice/beam: section circle radius must be > 0, got {}", a);
      iarg += 3;
    } else if (shape == "rect") {
      if (iarg + 3 >= narg)
        error->all(FLERR, "Bond style ice/beam: 'section rect' needs a width W and a height H");
      kind = SECTION_RECT;
      a = IceInput::number(lmp, STYLE, "section rect width W", arg[iarg + 2]);
      b = IceInput::number(lmp, STYLE, "section rect height H", arg[iarg + 3]);
      if (a <= 0.0 || b <= 0.0)
        error->all(FLERR, "Bond style ice/beam: section rect W and H must be > 0, got {} {}", a, b);
      iarg += 4;
    } else {
      error->all(FLERR, "Bond style ice/beam: section must be 'circle R' or 'rect W H', got '{}'", shape);
    }
  }

  int count = 0;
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
    count++;
  }
  if (count == 0) error->all(FLERR, "Bond style ice/beam: bond_coeff {} matches no bond type", arg[0]);
}

/* ---------------------------------------------------------------------- */

void BondIceBeam::init_style()
{
  IceInput::require_si_units(lmp, STYLE);    // bond_style may precede the box, and so the units command
  if (!atom->radius_flag || !atom->rmass_flag || !atom->quat_flag || !atom->omega_flag ||
      !atom->torque_flag || atom->molecular != Atom::MOLECULAR)
    error->all(FLERR,
               "Bond style ice/beam requires atom_style bpm/sphere (radius, mass, quaternion, omega, "
               "torque and bonds)");
  if (break_flag && force->newton_bond)
    error->all(FLERR,
               "Bond style ice/beam with 'break yes' requires newton_bond off (newton on off): both "
               "owners of a bond must see it break");

  dim3 = (domain->dimension == 3) ? 1 : 0;
  if (inertia_kind == INERTIA_DEFAULT) inertia_factor = dim3 ? icedem::kSphereInertia : icedem::kDiscInertia;
  else inertia_factor = (inertia_kind == INERTIA_SPHERE) ? icedem::kSphereInertia : icedem::kDiscInertia;
  // the integrator's disc keyword is not visible here: without keyword inertia, the time-step check
  // takes the smaller, sphere inertia, which bounds the step under either integrator
  dt_inertia_factor = inertia_kind == INERTIA_DEFAULT ? icedem::kSphereInertia : inertia_factor;

  damp_flag = 0;
  iso_all = 1;
  memory->destroy(inv_sigma_t);
  memory->destroy(inv_tau_s);
  memory->create(inv_sigma_t, atom->nbondtypes + 1, "bond:inv_sigma_t");
  memory->create(inv_tau_s, atom->nbondtypes + 1, "bond:inv_tau_s");
  inv_sigma_t[0] = inv_tau_s[0] = 0.0;
  for (int t = 1; t <= atom->nbondtypes; t++) {
    inv_sigma_t[t] = 1.0 / sigma_t[t];
    inv_tau_s[t] = 1.0 / tau_s[t];
    if (zeta[t] > 0.0) damp_flag = 1;
    if (section_kind[t] == SECTION_RECT && sec_a[t] != sec_b[t]) iso_all = 0;
  }
  if (damp_flag && !comm->ghost_velocity)
    error->all(FLERR,
               "Bond style ice/beam with damping (zeta > 0) requires ghost velocities: add "
               "'comm_modify vel yes'");
  // (only for a run or minimize: create_bonds also initialises, with the 1-2 weights it needs at 0)
  if (break_flag && force->pair && comm->me == 0 && update->whichflag != 0 &&
      (force->special_lj[1] != 1.0 || force->special_coul[1] != 1.0))
    error->warning(FLERR,
                   "Bond style ice/beam with 'break yes': special_bonds lj/coul 1-2 weights are not 1, so "
                   "pair contacts stay off between bonded particles even after their bond breaks; use "
                   "'special_bonds lj 1 1 1 coul 1 1 1'");

  // per-bond reference state, travelling with the atoms
  const int width = (atom->bond_per_atom > 0 ? atom->bond_per_atom : 1) * NV;
  Fix *fix = modify->get_fix_by_id(STORE_ID);
  if (!fix) fix = modify->add_fix(fmt::format("{} all ICE/STORE {}", STORE_ID, width));
  store = dynamic_cast<FixIceStore *>(fix);
  if (!store) error->all(FLERR, "Bond style ice/beam: fix {} exists but is not ICE/STORE", STORE_ID);
  if (store->width() != width)
    error->all(FLERR, "Bond style ice/beam: fix {} holds {} values per atom, this run needs {}", STORE_ID,
               store->width(), width);

  breaks.clear();
  for (auto *f : modify->get_fix_by_style("^ice/beam/breaks$"))
    if (auto *b = dynamic_cast<IceBreakListener *>(f)) breaks.push_back(b);
  velocities = damp_flag ? FixIceVelocities::use(lmp, "Bond style ice/beam") : nullptr;
  ledger = FixIceEnergy::find(lmp);
  if (ledger && damp_flag && force->newton_bond)
    error->all(FLERR, "Bond style ice/beam: compute ice/energy counts the bonds' damping with newton_bond "
               "off only (each owner tallies its own atoms): use 'newton on off'");
  if (update->whichflag == 1) check_orientation_integration();

  slots.invalidate();    // remap the bond list at the first compute
  need_check = true;
  dt_checked = 0.0;
  refresh_constants = true;
  select_kernel();
}

/* ----------------------------------------------------------------------
   largest bond length (reference where set), for the comm cutoff check
------------------------------------------------------------------------- */

double BondIceBeam::equilibrium_distance(int /*type*/)
{
  double rmax = 0.0;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      double r = (store && store->values) ? store->values[i][m * NV + R0] : 0.0;
      if (r == 0.0) {
        // closest_image, not minimum_image: its signature is the same in every LAMMPS >= 2Aug2023
        const int j = domain->closest_image(i, atom->map(atom->bond_atom[i][m]));
        if (j < 0) continue;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        r = std::sqrt(dx * dx + dy * dy + dz * dz);
      }
      if (r > rmax) rmax = r;
    }
  }
  double all = 0.0;
  MPI_Allreduce(&rmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all / 1.5;    // Comm multiplies the bond cutoff estimate by 1.5
}

/* ---------------------------------------------------------------------- */

void BondIceBeam::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int np1 = atom->nbondtypes + 1;
  fwrite(&E[1], sizeof(double), np1 - 1, fp);
  fwrite(&nu[1], sizeof(double), np1 - 1, fp);
  fwrite(&sigma_t[1], sizeof(double), np1 - 1, fp);
  fwrite(&tau_s[1], sizeof(double), np1 - 1, fp);
  fwrite(&zeta[1], sizeof(double), np1 - 1, fp);
  fwrite(&section_kind[1], sizeof(int), np1 - 1, fp);
  fwrite(&sec_a[1], sizeof(double), np1 - 1, fp);
  fwrite(&sec_b[1], sizeof(double), np1 - 1, fp);
}

void BondIceBeam::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int nt = atom->nbondtypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &E[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &nu[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &sigma_t[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &tau_s[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &zeta[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &section_kind[1], sizeof(int), nt, fp, nullptr, error);
    utils::sfread(FLERR, &sec_a[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &sec_b[1], sizeof(double), nt, fp, nullptr, error);
  }
  MPI_Bcast(&E[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&nu[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&sigma_t[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&tau_s[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&zeta[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&section_kind[1], nt, MPI_INT, 0, world);
  MPI_Bcast(&sec_a[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&sec_b[1], nt, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= nt; i++) setflag[i] = 1;
}

void BondIceBeam::write_restart_settings(FILE *fp)
{
  fwrite(&break_flag, sizeof(int), 1, fp);
  fwrite(&timoshenko_flag, sizeof(int), 1, fp);
  fwrite(&dtcheck_flag, sizeof(int), 1, fp);
  fwrite(&inertia_kind, sizeof(int), 1, fp);
  fwrite(&simd_flag, sizeof(int), 1, fp);
  fwrite(up, sizeof(double), 3, fp);
}

void BondIceBeam::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &break_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &timoshenko_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dtcheck_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &inertia_kind, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &simd_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, up, sizeof(double), 3, fp, nullptr, error);
  }
  MPI_Bcast(&break_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&timoshenko_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&dtcheck_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&inertia_kind, 1, MPI_INT, 0, world);
  MPI_Bcast(&simd_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(up, 3, MPI_DOUBLE, 0, world);
}

void BondIceBeam::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    std::string line = fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}", i, E[i], nu[i], sigma_t[i],
                                   tau_s[i], zeta[i]);
    if (section_kind[i] == SECTION_CIRCLE) line += fmt::format(" section circle {:.17g}", sec_a[i]);
    else if (section_kind[i] == SECTION_RECT) line += fmt::format(" section rect {:.17g} {:.17g}", sec_a[i], sec_b[i]);
    fprintf(fp, "%s\n", line.c_str());
  }
}

/* ----------------------------------------------------------------------
   axial part only: energy 1/2 k_a (r - L0)^2, fforce = -k_a (r - L0)/r
------------------------------------------------------------------------- */

double BondIceBeam::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0 || !store) return 0.0;
  const double r = std::sqrt(rsq);
  const double *s = IceBeamSlotState<tagint>::state_of(bonds(), i, j, type);
  if (!s) return 0.0;
  const double du = r - s[R0];
  fforce = (r > 0.0) ? -s[KA] * du / r : 0.0;
  return 0.5 * s[KA] * du * du;
}

double BondIceBeam::memory_usage()
{
  return Bond::memory_usage() + slots.memory_bytes() +
      static_cast<double>(maxrot) * (9 * sizeof(double) + 1);
}
