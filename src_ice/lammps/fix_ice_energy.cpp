/* ----------------------------------------------------------------------
   IceDEM: fix ICE/ENERGY, see fix_ice_energy.h and docs/compute_ice_energy.md
------------------------------------------------------------------------- */

#include "fix_ice_energy.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// the Term each Work block belongs to
constexpr int WORK_TERM[FixIceEnergy::NWORK] = {FixIceEnergy::NORMAL_DAMPING, FixIceEnergy::TANGENTIAL,
                                                FixIceEnergy::BOND_DAMPING, FixIceEnergy::DRAG};
constexpr int NRESTART = FixIceEnergy::NTERM + 2 * FixIceEnergy::NCARRIER;
}    // namespace

FixIceEnergy *FixIceEnergy::use(LAMMPS *lmp)
{
  Fix *fix = lmp->modify->get_fix_by_id(ID);
  if (!fix) fix = lmp->modify->add_fix(fmt::format("{} all ICE/ENERGY", ID));
  auto *ledger = dynamic_cast<FixIceEnergy *>(fix);
  if (!ledger) lmp->error->all(FLERR, "Compute ice/energy: fix ID {} exists but is not an ICE/ENERGY fix", ID);
  return ledger;
}

FixIceEnergy *FixIceEnergy::find(LAMMPS *lmp)
{
  return dynamic_cast<FixIceEnergy *>(lmp->modify->get_fix_by_id(ID));
}

FixIceEnergy::FixIceEnergy(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "Illegal fix ICE/ENERGY command: expected 'fix ID all ICE/ENERGY'");
  restart_global = 1;
}

FixIceEnergy::~FixIceEnergy()
{
  memory->destroy(record);
  memory->destroy(touched);
}

int FixIceEnergy::setmask()
{
  return PRE_FORCE | MIN_PRE_FORCE | END_OF_STEP;
}

// sum over owned atoms of F . v + T . omega for each work block of the record, in the atoms'
// order (an atom without entries adds nothing)
void FixIceEnergy::power(double *p) const
{
  double **v = atom->v;
  double **omega = atom->omega;
  const bool spin = atom->omega_flag != 0;
  for (int w = 0; w < NWORK; w++) p[w] = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!touched[i]) continue;
    const double *row = record[i];
    for (int w = 0; w < NWORK; w++, row += 6) {
      double q = row[0] * v[i][0] + row[1] * v[i][1] + row[2] * v[i][2];
      if (spin) q += row[3] * omega[i][0] + row[4] * omega[i][1] + row[5] * omega[i][2];
      p[w] += q;
    }
  }
}

// before the styles add this evaluation's forces: an empty record for every owned atom (the
// rows opened by the last evaluation are closed; the atoms may have been sorted since, which
// the flags, indexed by slot, do not mind)
void FixIceEnergy::clear_record()
{
  if (atom->nmax > nmax_record) {
    nmax_record = atom->nmax;
    memory->destroy(record);
    memory->destroy(touched);
    memory->create(record, nmax_record, NRECORD, "ice/energy:record");
    memory->create(touched, nmax_record, "ice/energy:touched");
    std::memset(touched, 0, nmax_record);
    opened.clear();
  }
  for (const int i : opened) touched[i] = 0;
  opened.clear();
}

// the first entry of atom i in this evaluation: its row starts empty
void FixIceEnergy::open_row(int i)
{
  touched[i] = 1;
  opened.push_back(i);
  std::memset(record[i], 0, sizeof(double) * NRECORD);
}

void FixIceEnergy::setup_pre_force(int /*vflag*/)
{
  setup_closed = false;
  clear_record();
}

void FixIceEnergy::pre_force(int /*vflag*/)
{
  clear_record();
}

void FixIceEnergy::min_pre_force(int /*vflag*/)
{
  clear_record();
}

// after the setup's forces, with the full-step velocities the run starts from: the power the
// first step's trapezoid starts with
void FixIceEnergy::setup(int /*vflag*/)
{
  power(power_last);
  setup_closed = true;
}

void FixIceEnergy::add_setup_work(Work w, int i, const icedem::Vec3 &f, const icedem::Vec3 &t)
{
  if (!setup_closed) {
    add_work(w, i, f, t);
    return;
  }
  const double *v = atom->v[i];
  const double *omega = atom->omega_flag ? atom->omega[i] : nullptr;
  power_last[w] += f.x * v[0] + f.y * v[1] + f.z * v[2];
  if (omega) power_last[w] += t.x * omega[0] + t.y * omega[1] + t.z * omega[2];
}

// after the second half kick: v and omega are the full-step ones; the work of this step's forces
// is the trapezoid of the last evaluation's power and this one's
void FixIceEnergy::end_of_step()
{
  double now[NWORK];
  power(now);
  const double dt = update->dt;
  for (int w = 0; w < NWORK; w++) {
    sums[WORK_TERM[w]] -= 0.5 * dt * (power_last[w] + now[w]);
    power_last[w] = now[w];
  }
}

void FixIceEnergy::carry_springs(Carrier c, double before, double after)
{
  if (primed[c]) sums[TANGENTIAL] += carried[c] - before;
  carried[c] = after;
  primed[c] = true;
}

// the sums over ranks (rank 0 keeps them on reading)
void FixIceEnergy::write_restart(FILE *fp)
{
  double mine[NRESTART], all[NRESTART];
  for (int t = 0; t < NTERM; t++) mine[t] = sums[t];
  for (int c = 0; c < NCARRIER; c++) {
    mine[NTERM + c] = carried[c];
    mine[NTERM + NCARRIER + c] = primed[c] ? 1.0 : 0.0;
  }
  MPI_Allreduce(mine, all, NRESTART, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    int size = NRESTART * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(all, sizeof(double), NRESTART, fp);
  }
}

void FixIceEnergy::restart(char *buf)
{
  const auto *all = reinterpret_cast<const double *>(buf);
  const bool root = comm->me == 0;
  for (int t = 0; t < NTERM; t++) sums[t] = root ? all[t] : 0.0;
  for (int c = 0; c < NCARRIER; c++) {
    carried[c] = root ? all[NTERM + c] : 0.0;
    primed[c] = all[NTERM + NCARRIER + c] > 0.0;
  }
}

double FixIceEnergy::memory_usage()
{
  return static_cast<double>(nmax_record) * (NRECORD * sizeof(double) + sizeof(char)) +
      static_cast<double>(opened.capacity()) * sizeof(int);
}
