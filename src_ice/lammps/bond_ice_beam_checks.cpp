/* ----------------------------------------------------------------------
   IceDEM: bond_style ice/beam, the checks of a run: that the bonded
   particles' frames are integrated, and the time step against the bonded
   lattice's critical step (core/beam_stability.h). See bond_ice_beam.h and
   docs/bond_ice_beam.md.
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"
#include "bond_ice_beam_kernel.h"

#include "core/beam_stability.h"
#include "core/timestep.h"
#include "fix_ice_store.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstddef>

using namespace LAMMPS_NS;

static const char *const STYLE = "Bond style ice/beam";
using LAMMPS_NS::IceBeamKernel::damping_of;
using LAMMPS_NS::IceBeamKernel::stiffness_of;

namespace {
constexpr double NO_BONDS_DT = 1.0e300;    // critical step reported when no bond is intact

// fix styles of this host that integrate the particles' orientations (atom->quat) along with
// their positions; any other time integrator leaves a bonded particle's frame fixed
constexpr const char *ORIENTATION_INTEGRATORS[] = {"nve/bpm/sphere"};
// fix styles that prescribe the motion (the user's to choose, as for a clamp): not integrators
constexpr const char *PRESCRIBED_MOTION[] = {"move"};

template <std::size_t N> bool style_in(const char *style, const char *const (&names)[N])
{
  for (const char *name : names)
    if (utils::strmatch(style, fmt::format("^{}", name))) return true;
  return false;
}
}    // namespace

/* ----------------------------------------------------------------------
   a run must turn the frames of the bonded particles it moves: every particle
   with an intact bond (and each bond partner held on this rank) that a time
   integrator moves must be in the group of an orientation integrator.
   Particles no integrator moves (clamps) or whose motion a fix prescribes
   keep their frame as their motion has it.
------------------------------------------------------------------------- */

void BondIceBeam::check_orientation_integration()
{
  const auto &fixes = modify->get_fix_list();
  const int nfix = static_cast<int>(fixes.size());
  int moved = 0, turned = 0;
  auto integrator = [](const Fix *f) { return f->time_integrate && !style_in(f->style, PRESCRIBED_MOTION); };
  for (const Fix *f : fixes) {
    if (!integrator(f)) continue;
    moved |= f->groupbit;
    if (style_in(f->style, ORIENTATION_INTEGRATORS)) turned |= f->groupbit;
  }
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  std::vector<int> culprit(nfix > 0 ? nfix : 1, 0);    // fixes that move such a particle
  bigint nbad = 0;
  tagint first = 0;
  auto check = [&](int i) {
    if (!(mask[i] & moved) || (mask[i] & turned)) return;
    nbad++;
    if (first == 0 || tag[i] < first) first = tag[i];
    for (int k = 0; k < nfix; k++)
      if (integrator(fixes[k]) && (mask[i] & fixes[k]->groupbit)) culprit[k] = 1;
  };
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      check(i);
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j >= 0 && j < nlocal) check(j);
    }
  bigint nbad_all = 0;
  MPI_Allreduce(&nbad, &nbad_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nbad_all == 0) return;
  tagint first_all = 0;
  const tagint mine = first > 0 ? first : MAXTAGINT;
  MPI_Allreduce(&mine, &first_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  std::vector<int> culprit_all(culprit.size(), 0);
  MPI_Allreduce(culprit.data(), culprit_all.data(), static_cast<int>(culprit.size()), MPI_INT, MPI_MAX, world);
  std::string names;
  for (int k = 0; k < nfix; k++)
    if (culprit_all[k]) names += fmt::format("{}fix {} ({})", names.empty() ? "" : ", ", fixes[k]->id, fixes[k]->style);
  std::string wanted;
  for (const char *name : ORIENTATION_INTEGRATORS) wanted += fmt::format("{}fix {}", wanted.empty() ? "" : " or ", name);
  error->all(FLERR,
             "Bond style ice/beam: {} bonded particle(s) (e.g. atom {}) are moved by {}, which leaves their "
             "orientation unchanged, so their bonds would resist no rotation; integrate them with {}",
             nbad_all, first_all, names, wanted);
}

/* ----------------------------------------------------------------------
   the time-step check, at the setup of every run (init_style clears
   dt_checked) and whenever the step changes (fix dt/reset, a timestep
   command between runs); otherwise it costs one comparison per step.
   Collective: update->dt is the same on every rank.
------------------------------------------------------------------------- */

void BondIceBeam::check_time_step()
{
  const double dtc = critical_timestep();
  if (update->dt > dtc)
    error->all(FLERR,
               "Bond style ice/beam: timestep {:.10g} exceeds the critical time step {:.10g} (ratio {:.4f}) "
               "of the bonded lattice (2/omega_max over axial, shear, bending and torsion modes); reduce "
               "the timestep or use 'bond_style ice/beam dtcheck no'",
               update->dt, dtc, update->dt / dtc);
  dt_checked = update->dt;
}

/* ----------------------------------------------------------------------
   critical time step: 2/sqrt(max over atoms of the sum over its bonds of the
   bond element's largest omega^2) (core/beam_stability.h bond_omega2). Collective.
------------------------------------------------------------------------- */

double BondIceBeam::critical_timestep()
{
  if (!store) error->all(FLERR, "Bond style ice/beam: critical time step needs a run or 'run 0' first");
  map_slots();
  double mine[2];
  slots.step_bounds(bonds(), atom->nlocal + atom->nghost, dt_inertia_factor, dim3 != 0, mine);
  double all[2] = {0.0, 0.0};
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_MAX, world);
  return all[0] > 0.0 ? icedem::critical_step(all[0], all[1]) : NO_BONDS_DT;
}
