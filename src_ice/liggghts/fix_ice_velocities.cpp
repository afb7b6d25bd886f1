/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: fix ICE/VELOCITIES, see fix_ice_velocities.h
------------------------------------------------------------------------- */

#include "fix_ice_velocities.h"

#include "ice_compat.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "update.h"

#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceVelocities *FixIceVelocities::use(LAMMPS *lmp, const char *user)
{
  Fix *fix = lmp->modify->find_fix_id(ID);
  if (!fix) {
    std::string id = ID, group = "all", style = STYLE;
    char *args[3] = {&id[0], &group[0], &style[0]};
    lmp->modify->add_fix(3, args);
    fix = lmp->modify->find_fix_id(ID);
  }
  auto *store = dynamic_cast<FixIceVelocities *>(fix);
  if (!store) icedem_liggghts::fail(lmp, FLERR, "{}: fix ID {} exists but is not an {} fix", user, ID, STYLE);
  return store;
}

FixIceVelocities::FixIceVelocities(LAMMPS *lmp, int narg, char **arg) : FixIceStore(lmp, narg, arg, WIDTH)
{
  if (narg != 3)
    icedem_liggghts::fail(lmp, FLERR, "Illegal fix {} command: expected 'fix ID group {}'", STYLE, STYLE);
  comm_forward = 6;
}

FixIceVelocities::~FixIceVelocities()
{
  memory->destroy(vset);
  memory->destroy(wset);
}

int FixIceVelocities::setmask()
{
  return PRE_FORCE | POST_RUN;    // with PRE_FORCE, setup_pre_force runs at the setup of a run
}

// the velocities of the current end state: an atom whose v, omega or time step differ from these at
// the next setup had them changed between runs
void FixIceVelocities::save_end_state(int i, double *row) const
{
  for (int k = 0; k < 3; k++) {
    row[V_END + k] = atom->v[i][k];
    row[W_END + k] = atom->omega_flag ? atom->omega[i][k] : 0.0;
  }
  row[DT_END] = update->dt;
}

const double *FixIceVelocities::resumed(int i) const
{
  const double *row = values[i];
  if (row[STAMP] != static_cast<double>(update->ntimestep) + 1.0 || row[DT_END] != update->dt) return nullptr;
  for (int k = 0; k < 3; k++) {
    if (row[V_END + k] != atom->v[i][k]) return nullptr;
    if (row[W_END + k] != (atom->omega_flag ? atom->omega[i][k] : 0.0)) return nullptr;
  }
  return row + V;
}

void FixIceVelocities::setup_pre_force(int /*vflag*/)
{
  if (atom->nmax > nmax_set) {
    nmax_set = atom->nmax;
    memory->destroy(vset);
    memory->destroy(wset);
    memory->create(vset, nmax_set, 3, "ice/velocities:vset");
    memory->create(wset, nmax_set, 3, "ice/velocities:wset");
  }
  for (int i = 0; i < atom->nlocal; i++) {
    const double *saved = resumed(i);
    for (int k = 0; k < 3; k++) {
      vset[i][k] = saved ? saved[V + k] : atom->v[i][k];
      wset[i][k] = saved ? saved[W + k] : (atom->omega_flag ? atom->omega[i][k] : 0.0);
    }
  }
  icedem_liggghts::forward_comm(comm, this);
  prepared = true;
}

bool FixIceVelocities::setup_velocities(double **&v, double **&omega) const
{
  if (!prepared || !update->setupflag) return false;
  v = vset;
  omega = wset;
  return true;
}

// just before the forces are evaluated: the velocities they will see, at the steps whose
// evaluation a later setup can repeat (the run's last step, a step that writes a restart file,
// on schedule or on a signal: Output::restart_requested); a run stopped before its last step
// continues from the current velocities
void FixIceVelocities::pre_force(int /*vflag*/)
{
  prepared = false;
  const bigint step = update->ntimestep;
  if (step != update->laststep && !output->restart_requested(step)) return;
  double **v = atom->v, **omega = atom->omega;
  const bool spin = atom->omega_flag != 0;
  const double stamp = static_cast<double>(step) + 1.0;
  for (int i = 0; i < atom->nlocal; i++) {
    double *row = values[i];
    for (int k = 0; k < 3; k++) {
      row[V + k] = v[i][k];
      row[W + k] = spin ? omega[i][k] : 0.0;
    }
    row[STAMP] = stamp;
  }
}

void FixIceVelocities::post_run()
{
  prepared = false;
  for (int i = 0; i < atom->nlocal; i++) save_end_state(i, values[i]);
}

// a restart file is written at the end of a step or of a run: the state it holds is the end state
int FixIceVelocities::pack_restart(int i, double *buf)
{
  const int n = FixIceStore::pack_restart(i, buf);
  save_end_state(i, buf + 1);
  return n;
}

int FixIceVelocities::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  // a ghost's velocity as the atom style sends it: shifted by the box's rate of change across a
  // deforming periodic boundary (fix deform remap v)
  double dv[3] = {0.0, 0.0, 0.0};
  const bool remap = pbc_flag && domain->deform_vremap;
  if (remap) {
    const double *h = domain->h_rate;
    dv[0] = pbc[0] * h[0] + pbc[5] * h[5] + pbc[4] * h[4];
    dv[1] = pbc[1] * h[1] + pbc[3] * h[3];
    dv[2] = pbc[2] * h[2];
  }
  const int *mask = atom->mask;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    const bool shift = remap && (mask[j] & domain->deform_groupbit);
    for (int c = 0; c < 3; c++) buf[m++] = shift ? vset[j][c] + dv[c] : vset[j][c];
    for (int c = 0; c < 3; c++) buf[m++] = wset[j][c];
  }
  return comm_forward;    // LIGGGHTS's pack_comm returns the count per atom (ice_compat.h)
}

void FixIceVelocities::unpack_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int c = 0; c < 3; c++) vset[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) wset[i][c] = buf[m++];
  }
}

double FixIceVelocities::memory_usage()
{
  return FixIceStore::memory_usage() + static_cast<double>(nmax_set) * 6 * sizeof(double);
}
