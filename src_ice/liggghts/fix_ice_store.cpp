/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: fix ICE/STORE, see fix_ice_store.h
------------------------------------------------------------------------- */

#include "fix_ice_store.h"

#include "ice_compat.h"

#include "atom.h"
#include "memory.h"

#include <algorithm>

using namespace LAMMPS_NS;

FixIceStore::FixIceStore(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 4)
    icedem_liggghts::fail(lmp, FLERR, "Illegal fix {} command: expected 'fix ID group {} width'", STYLE, STYLE);
  nvalues = icedem_liggghts::integer(lmp, "Fix ICE/STORE", "width", arg[3]);
  if (nvalues <= 0) icedem_liggghts::fail(lmp, FLERR, "Fix {} width must be positive, got {}", STYLE, nvalues);
  setup_store();
}

FixIceStore::FixIceStore(LAMMPS *lmp, int narg, char **arg, int width) : Fix(lmp, narg, arg), nvalues(width)
{
  setup_store();
}

void FixIceStore::setup_store()
{
  restart_peratom = 1;
  peratom_flag = 1;    // dumpable as f_ID[k], for checks and debugging
  size_peratom_cols = nvalues;
  peratom_freq = 1;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);    // grow
  atom->add_callback(1);    // restart
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
  // the rows are set: LIGGGHTS's Modify::setup would call set_arrays again on every atom of a fix
  // created since the last run, after that run's setup force evaluation, wiping what a style
  // created in init_style (bond_style ice/beam's reference state) stored there
  just_created = 0;
}

FixIceStore::~FixIceStore()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(values);
}

void FixIceStore::grow_arrays(int nmax)
{
  memory->grow(values, nmax, nvalues, "ice/store:values");
  array_atom = values;
}

void FixIceStore::copy_arrays(int from, int to, int /*delflag*/)
{
  std::copy(values[from], values[from] + nvalues, values[to]);
}

void FixIceStore::set_arrays(int i)
{
  std::fill(values[i], values[i] + nvalues, 0.0);
}

int FixIceStore::pack_exchange(int i, double *buf)
{
  std::copy(values[i], values[i] + nvalues, buf);
  return nvalues;
}

int FixIceStore::unpack_exchange(int nlocal, double *buf)
{
  std::copy(buf, buf + nvalues, values[nlocal]);
  return nvalues;
}

// restart layout per atom: [count = width + 1, values...], the count first as the engine expects
int FixIceStore::pack_restart(int i, double *buf)
{
  buf[0] = nvalues + 1;
  std::copy(values[i], values[i] + nvalues, buf + 1);
  return nvalues + 1;
}

void FixIceStore::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  if (stored != nvalues)
    icedem_liggghts::fail_one(lmp, FLERR, "Fix {} {}: restart holds {} values per atom, this run needs {}", style,
                              id, stored, nvalues);
  std::copy(&extra[nlocal][m + 1], &extra[nlocal][m + 1] + nvalues, values[nlocal]);
}

int FixIceStore::size_restart(int /*i*/)
{
  return nvalues + 1;
}

int FixIceStore::maxsize_restart()
{
  return nvalues + 1;
}

double FixIceStore::memory_usage()
{
  return static_cast<double>(atom->nmax) * nvalues * sizeof(double);
}
