/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/orient, see fix_ice_orient.h
------------------------------------------------------------------------- */

#include "fix_ice_orient.h"

#include "core/orientation.h"
#include "ice_compat.h"

#include "atom.h"
#include "comm.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceOrient::FixIceOrient(LAMMPS *lmp, int narg, char **arg) : FixIceStore(lmp, narg, arg, 4)
{
  if (narg != 3) icedem_liggghts::fail(lmp, FLERR, "Illegal fix {} command: expected 'fix ID group {}'", STYLE, STYLE);
  if (!atom->omega_flag)
    icedem_liggghts::fail(lmp, FLERR, "Fix {} requires atoms with an angular velocity (atom_style sphere)", STYLE);
  comm_forward = 4;
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);    // the base class set zeros
}

int FixIceOrient::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE;
}

void FixIceOrient::set_arrays(int i)
{
  values[i][0] = 1.0;
  values[i][1] = values[i][2] = values[i][3] = 0.0;
}

/* ----------------------------------------------------------------------
   the quaternion turns with the omega of the half step, so every time
   integrator must have run before this fix in the step
------------------------------------------------------------------------- */

void FixIceOrient::init()
{
  int me = -1;
  for (int k = 0; k < modify->nfix; k++)
    if (modify->fix[k] == this) me = k;
  for (int k = me + 1; k < modify->nfix; k++)
    if (modify->fix[k]->time_integrate)
      icedem_liggghts::fail(lmp, FLERR,
                            "Fix {} {} must be defined after the time integrator fix {} ({}): it turns each "
                            "particle by the angular velocity that integrator has just updated",
                            id, STYLE, modify->fix[k]->id, modify->fix[k]->style);
  half_dt = 0.5 * update->dt;
}

void FixIceOrient::initial_integrate(int /*vflag*/)
{
  double **omega = atom->omega;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) icedem::turn_by_spin(values[i], omega[i], half_dt);
}

// the ghosts' orientations, for the bond styles' force evaluation
void FixIceOrient::setup_pre_force(int /*vflag*/)
{
  icedem_liggghts::forward_comm(comm, this);
}

void FixIceOrient::pre_force(int /*vflag*/)
{
  icedem_liggghts::forward_comm(comm, this);
}

int FixIceOrient::pack_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    std::memcpy(buf + m, values[list[k]], 4 * sizeof(double));
    m += 4;
  }
  return comm_forward;    // LIGGGHTS's pack_comm returns the count per atom (ice_compat.h)
}

void FixIceOrient::unpack_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) std::memcpy(values[first + k], buf + 4 * k, 4 * sizeof(double));
}
