/* ----------------------------------------------------------------------
   IceDEM: fix ice/guard, see fix_ice_guard.h and docs/fix_ice_guard.md; the
   energy check is in fix_ice_guard_energy.cpp
------------------------------------------------------------------------- */

#include "fix_ice_guard.h"
#include "intact_bond.h"

#include "core/constants.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *const STYLE = "Fix ice/guard";

namespace {
// bits of the per-atom quantities that can be non-finite, in the order they are reported
enum { BAD_X = 1, BAD_V = 2, BAD_F = 4, BAD_OMEGA = 8, BAD_TORQUE = 16 };

std::string bad_names(int code)
{
  static const char *const names[5] = {"position", "velocity", "force", "angular velocity", "torque"};
  std::string out;
  for (int k = 0; k < 5; k++)
    if (code & (1 << k)) out += (out.empty() ? "" : ", ") + std::string(names[k]);
  return out;
}
}    // namespace

FixIceGuard::FixIceGuard(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
  nevery = 1;

  int iarg = 3;
  auto need = [&](const char *key, int n, const char *what) {
    if (iarg + n >= narg)
      error->all(FLERR, "{} {}: keyword {} needs {} value(s) ({})", STYLE, id, key, n, what);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "every") {
      need("every", 1, "N steps");
      every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every < 1) error->all(FLERR, "{} {}: every must be >= 1 step, got {}", STYLE, id, every);
      iarg += 2;
    } else if (key == "overlap/every") {
      need("overlap/every", 1, "N steps");
      overlap_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (overlap_every < 1)
        error->all(FLERR, "{} {}: overlap/every must be >= 1 step, got {}", STYLE, id, overlap_every);
      iarg += 2;
    } else if (key == "overlap") {
      need("overlap", 1, "auto, none or a fraction of the smaller radius");
      const std::string val = arg[iarg + 1];
      if (val == "auto") overlap_mode = OVERLAP_AUTO;
      else if (val == "none") overlap_mode = OVERLAP_NONE;
      else {
        overlap_mode = OVERLAP_FIXED;
        overlap_fixed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(overlap_fixed > 0.0 && overlap_fixed <= 2.0))
          error->all(FLERR, "{} {}: overlap bound must be auto, none or a fraction of the smaller radius "
                     "in (0, 2], got {}", STYLE, id, val);
      }
      iarg += 2;
    } else if (key == "ke") {
      if (iarg + 1 < narg && strcmp(arg[iarg + 1], "no") == 0) {
        ke_check = 0;
        iarg += 2;
        continue;
      }
      need("ke", 3, "growth factor N, window M steps, unexplained fraction f; or 'no'");
      ke_check = 1;
      limits.growth = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      window = utils::bnumeric(FLERR, arg[iarg + 2], false, lmp);
      limits.unexplained = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(limits.growth > 1.0 && std::isfinite(limits.growth)))
        error->all(FLERR, "{} {}: ke growth factor N must be a number > 1, got {}", STYLE, id, arg[iarg + 1]);
      if (window < 1) error->all(FLERR, "{} {}: ke window M must be >= 1 step, got {}", STYLE, id, window);
      if (!(limits.unexplained > 0.0 && limits.unexplained <= 1.0))
        error->all(FLERR, "{} {}: ke unexplained fraction f must be in (0, 1], got {}", STYLE, id, arg[iarg + 3]);
      iarg += 4;
    } else if (key == "kemin") {
      need("kemin", 1, "energy");
      limits.ke_min = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(limits.ke_min >= 0.0 && std::isfinite(limits.ke_min)))
        error->all(FLERR, "{} {}: kemin must be a finite energy >= 0, got {}", STYLE, id, arg[iarg + 1]);
      iarg += 2;
    } else if (key == "driven") {
      need("driven", 1, "auto, none or a group ID");
      const std::string val = arg[iarg + 1];
      if (val == "auto") driven_mode = DRIVEN_AUTO;
      else if (val == "none") driven_mode = DRIVEN_NONE;
      else {
        if (group->find(val) < 0) error->all(FLERR, "{} {}: driven group {} does not exist", STYLE, id, val);
        driven_mode = DRIVEN_GROUP;
        driven_group = val;
      }
      iarg += 2;
    } else if (key == "disc") {
      need("disc", 1, "yes or no");
      disc = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "lost") {
      need("lost", 1, "yes or no");
      lost_check = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "{} {}: unknown keyword '{}' (expected every, overlap, overlap/every, ke, kemin, "
                 "driven, disc or lost)", STYLE, id, key);
    }
  }

  // stored energy of pair and bond forces, for the energy balance (never of fixes: their work
  // is external and measured)
  if (ke_check) {
    id_pe = std::string(id) + "_guard_pe";
    c_pe = modify->add_compute(id_pe + " all pe pair bond angle dihedral improper kspace");
  }
}

FixIceGuard::~FixIceGuard()
{
  if (!id_pe.empty() && modify->get_compute_by_id(id_pe)) modify->delete_compute(id_pe);
}

int FixIceGuard::setmask()
{
  int mask = END_OF_STEP | PRE_EXCHANGE;
  if (ke_check) mask |= PRE_REVERSE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixIceGuard::init()
{
  if (ke_check) {
    c_pe = modify->get_compute_by_id(id_pe);
    if (!c_pe) error->all(FLERR, "{} {}: its energy compute {} was deleted", STYLE, id, id_pe);
    if (!atom->rmass_flag && !atom->mass)
      error->all(FLERR, "{} {}: the kinetic-energy check needs atom masses", STYLE, id);
    sum_ghosts = (force->newton_pair || force->newton_bond) ? 1 : 0;
    if (sum_ghosts && !comm->ghost_velocity)
      error->all(FLERR, "{} {}: with newton on, the kinetic-energy check needs ghost velocities: use "
                 "'comm_modify vel yes', or 'newton off', or the keyword 'ke no'", STYLE, id);
    const int use_disc = disc < 0 ? (domain->dimension == 2) : disc;
    inertia = use_disc ? icedem::kDiscInertia : icedem::kSphereInertia;

    drivenbit = 0;
    if (driven_mode == DRIVEN_GROUP) {
      const int g = group->find(driven_group);
      if (g < 0) error->all(FLERR, "{} {}: driven group {} does not exist", STYLE, id, driven_group);
      drivenbit = group->bitmask[g];
    }
    // atoms integrated from their forces: in the group of a time integrator other than fix move;
    // the others (fix move, or no integrator: frozen) are driven, and only the pair and bond
    // forces on them count, as the work the driver does on the rest
    int integ = 0;
    for (auto *fix : modify->get_fix_list()) {
      if (!fix->time_integrate) continue;
      if (strcmp(fix->style, "move") == 0 && driven_mode == DRIVEN_AUTO) drivenbit |= fix->groupbit;
      else if (strcmp(fix->style, "move") == 0 && driven_mode == DRIVEN_GROUP) continue;
      else integ |= fix->groupbit;
    }
    integbit = integ & ~drivenbit;
    // the stored energy at setup
    if (force->pair || force->bond) c_pe->addstep(update->ntimestep);
  }

  watched.clear();
  if (overlap_mode != OVERLAP_NONE && force->pair) {
    for (const char *name : {"ice/contact", "ice/floe"}) {
      std::vector<Pair *> found;
      if (Pair *p = force->pair_match(name, 1, 0)) found.push_back(p);
      else
        for (int k = 1;; k++) {
          Pair *p = force->pair_match(name, 1, k);
          if (!p) break;
          found.push_back(p);
        }
      for (Pair *p : found) {
        int dim = -1;
        auto **bound = static_cast<double **>(p->extract("overlap_bound", dim));
        if (!bound || dim != 2)
          error->all(FLERR, "{} {}: pair style {} does not state its overlap bound", STYLE, id, name);
        int cdim = -1;
        auto *col = static_cast<int *>(p->extract("overlap_exempt", cdim));
        watched.push_back({p, name, bound, col ? *col : -1});
      }
    }
    if (!radius_ok()) watched.clear();
  }
}

bool FixIceGuard::radius_ok() const
{
  return atom->radius_flag != 0;
}

void FixIceGuard::setup(int /*vflag*/)
{
  state = UNARMED;
  accumulating = 0;
  ke_window.clear();
  last_unexplained = 0.0;
  max_overlap = 0.0;
  check_finite("at the setup of the run", 0);
  if (!watched.empty()) check_overlaps();
  if (ke_check) {
    double u;
    if (stored_energy(u)) u_last = u;
    int tag_max;
    double ke_max;
    last_ke = kinetic_energy(ke_max, tag_max);
    ke_window.emplace_back(update->ntimestep, last_ke);
  }
}

/* ---------------------------------------------------------------------- */

// reneighbouring steps, before atoms migrate: a non-finite position or an atom outside a fixed
// boundary would be lost there
void FixIceGuard::pre_exchange()
{
  check_finite("before reneighbouring", 1);
  if (lost_check) check_lost();
}

void FixIceGuard::pre_reverse(int /*eflag*/, int /*vflag*/)
{
  if (accumulating) p_int_local = power_internal();
}

void FixIceGuard::end_of_step()
{
  const bigint step = update->ntimestep;
  if (accumulating) w_local += update->dt * (power_total() - p_int_local);

  // non-finite values: every N steps, and on every step that writes output
  if (step % every == 0 || step == output->next || step == update->laststep) check_finite("", 0);
  if (!watched.empty() && step % overlap_every == 0) check_overlaps();
  if (ke_check) sample_energy();
}

/* ---------------------------------------------------------------------- */

void FixIceGuard::check_finite(const char *when, int positions_only)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega_flag ? atom->omega : nullptr;
  double **torque = atom->torque_flag ? atom->torque : nullptr;

  // one branch-free pass over the whole arrays; the atom is looked for only when it fires
  bool any = nlocal > 0 && icedem::any_non_finite(&x[0][0], 3L * nlocal);
  if (!positions_only && nlocal > 0) {
    any = any || icedem::any_non_finite(&v[0][0], 3L * nlocal) || icedem::any_non_finite(&f[0][0], 3L * nlocal);
    if (omega) any = any || icedem::any_non_finite(&omega[0][0], 3L * nlocal);
    if (torque) any = any || icedem::any_non_finite(&torque[0][0], 3L * nlocal);
  }
  double mine = DBL_MAX;    // smallest tag of a watched atom with a non-finite value
  if (any)
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      bool bad = icedem::any_non_finite(x[i], 3);
      if (!positions_only) {
        bad = bad || icedem::any_non_finite(v[i], 3) || icedem::any_non_finite(f[i], 3);
        if (omega) bad = bad || icedem::any_non_finite(omega[i], 3);
        if (torque) bad = bad || icedem::any_non_finite(torque[i], 3);
      }
      if (bad) mine = std::min(mine, static_cast<double>(atom->tag[i]));
    }
  double worst = DBL_MAX;
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE, MPI_MIN, world);
  if (worst == DBL_MAX) return;

  // the owner hands the atom's values to every rank, so that all stop with the same message
  const auto tag = static_cast<tagint>(worst);
  double info[10] = {0.0}, all[10];
  const int i = atom->map(tag);
  if (i >= 0 && i < nlocal) {
    int code = 0;
    if (icedem::any_non_finite(x[i], 3)) code |= BAD_X;
    if (icedem::any_non_finite(v[i], 3)) code |= BAD_V;
    if (icedem::any_non_finite(f[i], 3)) code |= BAD_F;
    if (omega && icedem::any_non_finite(omega[i], 3)) code |= BAD_OMEGA;
    if (torque && icedem::any_non_finite(torque[i], 3)) code |= BAD_TORQUE;
    info[0] = code;
    for (int k = 0; k < 3; k++) {
      info[1 + k] = x[i][k];
      info[4 + k] = v[i][k];
      info[7 + k] = f[i][k];
    }
  }
  MPI_Allreduce(info, all, 10, MPI_DOUBLE, MPI_SUM, world);
  const int code = static_cast<int>(all[0]);
  error->all(FLERR,
             "{} {}: step {}{}{}: atom {} has a non-finite {} (x = {} {} {}, v = {} {} {}, f = {} {} {}); "
             "the run is stopped before the value spreads or is written",
             STYLE, id, update->ntimestep, *when ? " " : "", when, tag, bad_names(code), all[1], all[2],
             all[3], all[4], all[5], all[6], all[7], all[8], all[9]);
}

void FixIceGuard::check_lost()
{
  if (domain->triclinic) return;
  // an atom is lost at the exchange when it is outside a fixed boundary, or, in a periodic
  // dimension that one rank spans, when it moved more than a box length beyond it (it is
  // remapped only once)
  const double *lo = domain->boxlo, *hi = domain->boxhi, *prd = domain->prd;
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  double lim_lo[3], lim_hi[3];
  int any = 0;
  for (int d = 0; d < 3; d++) {
    lim_lo[d] = -DBL_MAX;
    lim_hi[d] = DBL_MAX;
    if (periodic[d]) {
      if (comm->procgrid[d] == 1) {
        lim_lo[d] = lo[d] - prd[d];
        lim_hi[d] = hi[d] + prd[d];
        any = 1;
      }
    } else {
      if (domain->boundary[d][0] == 1) lim_lo[d] = lo[d], any = 1;
      if (domain->boundary[d][1] == 1) lim_hi[d] = hi[d], any = 1;
    }
  }
  if (!any) return;
  double **x = atom->x;
  const int *mask = atom->mask;
  double mine = DBL_MAX;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++)
      if (x[i][d] < lim_lo[d] || x[i][d] >= lim_hi[d]) mine = std::min(mine, static_cast<double>(atom->tag[i]));
  }
  double worst = DBL_MAX;
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE, MPI_MIN, world);
  if (worst == DBL_MAX) return;
  const auto tag = static_cast<tagint>(worst);
  double info[3] = {0.0, 0.0, 0.0}, all[3];
  const int i = atom->map(tag);
  if (i >= 0 && i < atom->nlocal)
    for (int d = 0; d < 3; d++) info[d] = x[i][d];
  MPI_Allreduce(info, all, 3, MPI_DOUBLE, MPI_SUM, world);
  error->all(FLERR,
             "{} {}: step {}: atom {} at ({} {} {}) has left the box (box {} {} {} to {} {} {}: through a fixed "
             "boundary, or by more than a box length in a periodic dimension) and would be lost; the run is "
             "stopped (keyword 'lost no' allows it)",
             STYLE, id, update->ntimestep, tag, all[0], all[1], all[2], lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
}

/* ---------------------------------------------------------------------- */

bool FixIceGuard::is_bonded(int i, int j) const
{
  if (atom->molecular != Atom::MOLECULAR || !atom->num_bond) return false;
  const int *nb = atom->num_bond;
  if (lists_intact_bond(i, atom->tag[j], nb, atom->bond_type, atom->bond_atom)) return true;
  return j < atom->nlocal && lists_intact_bond(j, atom->tag[i], nb, atom->bond_type, atom->bond_atom);
}

// Every listed pair of the watched styles that overlaps by more than its bound, unless an intact
// bond joins it (the bond carries that load) or the style exempts it (a failed ice/floe contact).
// The reported pair is the one with the smallest (lower ID, higher ID), whatever the ranks.
void FixIceGuard::check_overlaps()
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type, *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double *special_lj = force->special_lj;
  double worst_frac = 0.0;
  double mine[2] = {DBL_MAX, DBL_MAX};
  double detail[4] = {0.0, 0.0, 0.0, 0.0};    // overlap, fraction, bound, watched index
  for (size_t w = 0; w < watched.size(); w++) {
    const Watched &s = watched[w];
    NeighList *list = s.pair->list;
    if (!list) continue;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      if (!(mask[i] & groupbit)) continue;
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int sb = (jlist[jj] >> SBBITS) & 3;
        if (sb && special_lj[sb] == 0.0) continue;
        const int j = jlist[jj] & NEIGHMASK;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        const double radsum = radius[i] + radius[j];
        if (rsq >= radsum * radsum) continue;
        const double r = std::sqrt(rsq);
        const double frac = icedem::overlap_fraction(radius[i], radius[j], r);
        const double bound = overlap_mode == OVERLAP_FIXED ? overlap_fixed : s.bound[type[i]][type[j]];
        if (bound <= 0.0 || frac <= bound) {
          if (frac > worst_frac && !is_bonded(i, j)) worst_frac = frac;
          continue;
        }
        if (is_bonded(i, j)) continue;
        worst_frac = std::max(worst_frac, frac);
        if (s.exempt_column >= 0) {
          double fforce;
          s.pair->single(i, j, type[i], type[j], rsq, 1.0, 1.0, fforce);
          if (s.pair->svector[s.exempt_column] != 0.0) continue;
        }
        const double lo = std::min(tag[i], tag[j]), hi = std::max(tag[i], tag[j]);
        if (lo < mine[0] || (lo == mine[0] && hi < mine[1])) {
          mine[0] = lo;
          mine[1] = hi;
          detail[0] = radsum - r;
          detail[1] = frac;
          detail[2] = bound;
          detail[3] = static_cast<double>(w);
        }
      }
    }
  }
  stop_on_overlap(worst_frac, mine, detail);
}

// the largest overlap over the ranks, and the stop on the pair with the smallest IDs found beyond
// its bound (mine: this rank's, DBL_MAX if none; detail: its overlap, fraction, bound, watched index)
void FixIceGuard::stop_on_overlap(double worst_frac, const double mine[2], double detail[4])
{
  double worst_all = 0.0;
  MPI_Allreduce(&worst_frac, &worst_all, 1, MPI_DOUBLE, MPI_MAX, world);
  max_overlap = std::max(max_overlap, worst_all);
  double lo_all;
  MPI_Allreduce(&mine[0], &lo_all, 1, MPI_DOUBLE, MPI_MIN, world);
  if (lo_all == DBL_MAX) return;
  double hi_mine = mine[0] == lo_all ? mine[1] : DBL_MAX, hi_all;
  MPI_Allreduce(&hi_mine, &hi_all, 1, MPI_DOUBLE, MPI_MIN, world);
  // the same pair can be found on two ranks (a ghost partner): one copy of its details is used
  int me_has = (mine[0] == lo_all && mine[1] == hi_all) ? comm->me : comm->nprocs, owner;
  MPI_Allreduce(&me_has, &owner, 1, MPI_INT, MPI_MIN, world);
  MPI_Bcast(detail, 4, MPI_DOUBLE, owner, world);
  const Watched &s = watched[static_cast<size_t>(detail[3])];
  error->all(FLERR,
             "{} {}: step {}: atoms {} and {} overlap by {} = {:.4g} of the smaller radius, beyond the "
             "bound {:.4g} {}; the run is stopped",
             STYLE, id, update->ntimestep, static_cast<tagint>(lo_all), static_cast<tagint>(hi_all), detail[0],
             detail[1], detail[2],
             overlap_mode == OVERLAP_FIXED ? std::string("set by the keyword 'overlap'")
                                           : fmt::format("that pair style {} promises (keyword 'overlap' "
                                                         "overrides it)", s.name));
}

double FixIceGuard::compute_vector(int n)
{
  if (n == 0) return max_overlap;
  if (n == 1) return last_ke;
  return last_unexplained;
}
