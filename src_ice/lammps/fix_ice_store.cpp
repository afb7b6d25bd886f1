/* ----------------------------------------------------------------------
   IceDEM: fix ICE/STORE, see fix_ice_store.h
------------------------------------------------------------------------- */

#include "fix_ice_store.h"

#include "atom.h"
#include "error.h"
#include "memory.h"

#include <algorithm>

using namespace LAMMPS_NS;

FixIceStore::FixIceStore(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 4) error->all(FLERR, "Illegal fix ICE/STORE command: expected 'fix ID group ICE/STORE width'");
  nvalues = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nvalues <= 0) error->all(FLERR, "Fix ICE/STORE width must be positive, got {}", nvalues);
  setup_store();
}

FixIceStore::FixIceStore(LAMMPS *lmp, int narg, char **arg, int width) : Fix(lmp, narg, arg), nvalues(width)
{
  setup_store();
}

void FixIceStore::setup_store()
{
  restart_peratom = 1;
  maxexchange = nvalues;
  peratom_flag = 1;    // dumpable as f_ID[k], readable from Python, for checks and debugging
  size_peratom_cols = nvalues;
  peratom_freq = 1;
  create_attribute = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixIceStore::~FixIceStore()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(values);
}

int FixIceStore::setmask()
{
  return 0;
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

// restart layout per atom: [count = width + 1, values...], the count first as LAMMPS expects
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
    error->one(FLERR, "Fix ICE/STORE {}: restart holds {} values per atom, this run needs {}", id,
               stored, nvalues);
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
