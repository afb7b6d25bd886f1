/* ----------------------------------------------------------------------
   IceDEM: the base of the contact pair styles ice/contact and ice/floe, see
   pair_ice_base.h and docs/design.md
------------------------------------------------------------------------- */

#include "pair_ice_base.h"
#include "intact_bond.h"

#include "contact_history.h"
#include "fix_ice_energy.h"
#include "fix_ice_velocities.h"
#include "ice_param.h"
#include "core/contact.h"
#include "core/timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace LAMMPS_NS;

PairIceBase::PairIceBase(LAMMPS *lmp, const char *style, const char *history_id, int nhist,
                         Limit limit_kind) :
    Pair(lmp), style_name(style), limit(limit_kind)
{
  IceInput::require_si_units(lmp, "Pair style " + style_name);
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  finitecutflag = 1;
  no_virial_fdotr_compute = 1;
  nextra = 3;    // contacts, plastic (ice/contact) or failed (ice/floe) contacts, sliding contacts
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  single_extra = 6;    // fn, |ft|, overlap, plastic offset, plastic or failed flag, sliding flag
  svector = new double[single_extra];
  history = new ContactHistory(lmp, style_name, history_id, nhist);
}

PairIceBase::~PairIceBase()
{
  delete[] pvector;
  delete[] svector;
  delete history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(mu);
    memory->destroy(strength);
    memory->destroy(zeta);
    memory->destroy(coeffs);
    delete[] maxrad;
    delete[] minmass;
  }
  memory->destroy(overlap_bound);
}

void PairIceBase::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(E, n, n, "pair:E");
  memory->create(nu, n, n, "pair:nu");
  memory->create(mu, n, n, "pair:mu");
  memory->create(strength, n, n, "pair:strength");
  memory->create(zeta, n, n, "pair:zeta");
  memory->create(coeffs, n, n, "pair:coeffs");
  maxrad = new double[n];
  minmass = new double[n];
  for (int i = 0; i < n; i++) maxrad[i] = minmass[i] = 0.0;
}

int PairIceBase::parse_common_keyword(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  const std::string style = "Pair style " + style_name;
  auto need = [&](int nval) {
    if (iarg + nval >= narg)
      error->all(FLERR, "Pair style {}: keyword '{}' needs {} value(s)", style_name, key, nval);
  };
  if (key == "maxpartner") {
    need(1);
    maxpartner = IceInput::integer(lmp, style, "keyword maxpartner", arg[iarg + 1]);
    if (maxpartner < 1 || maxpartner > 1000)
      error->all(FLERR, "Pair style {}: maxpartner must be in [1, 1000], got {}", style_name, maxpartner);
    return 2;
  }
  if (key == "dtcheck") {
    need(1);
    dtcheck = IceInput::logical(lmp, style, "keyword dtcheck", arg[iarg + 1]);
    return 2;
  }
  return 0;
}

void PairIceBase::parse_coeff_values(int narg, char **arg, const char *strength_name,
                                        double values[5])
{
  if (narg != 7)
    error->all(FLERR,
               "Pair style {}: pair_coeff needs 7 arguments 'I J E nu mu {} zeta', got {}",
               style_name, strength_symbol, narg);
  const char *names[5] = {"Young's modulus E", "Poisson ratio nu", "friction coefficient mu",
                          strength_name, "damping ratio zeta"};
  for (int k = 0; k < 5; k++)
    values[k] = IceInput::number(lmp, "Pair style " + style_name,
                                 fmt::format("{} (pair_coeff arg {})", names[k], k + 3), arg[k + 2]);
  if (!(values[0] > 0.0))
    error->all(FLERR, "Pair style {}: {} must be > 0, got {} (pair_coeff arg 3)", style_name, names[0],
               values[0]);
  if (!(values[1] > -1.0 && values[1] <= 0.5))
    error->all(FLERR, "Pair style {}: {} must be in (-1, 0.5], got {} (pair_coeff arg 4)", style_name,
               names[1], values[1]);
  if (!(values[2] >= 0.0))
    error->all(FLERR, "Pair style {}: {} must be >= 0, got {} (pair_coeff arg 5)", style_name, names[2],
               values[2]);
  if (!(values[3] >= 0.0))
    error->all(FLERR, "Pair style {}: {} must be >= 0 (0 = no limit), got {} (pair_coeff arg 6)",
               style_name, names[3], values[3]);
  if (!(values[4] >= 0.0 && values[4] < 1.0))
    error->all(FLERR, "Pair style {}: {} must be in [0, 1), got {} (pair_coeff arg 7)", style_name,
               names[4], values[4]);
}

void PairIceBase::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Pair style {}: pair_coeff needs 7 arguments 'I J E nu mu {} zeta', got {}",
               style_name, strength_symbol, narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  double val[5];
  parse_coeff_values(narg, arg, strength_label, val);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      E[i][j] = val[0];
      nu[i][j] = val[1];
      mu[i][j] = val[2];
      strength[i][j] = val[3];
      zeta[i][j] = val[4];
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Pair style {}: pair_coeff {} {} sets no type pair", style_name, arg[0], arg[1]);
}

// I != J without pair_coeff: E harmonic mean (springs in series), nu arithmetic mean,
// mu and zeta geometric means, strength the smaller of the two non-zero values
void PairIceBase::mix(int i, int j)
{
  E[i][j] = 2.0 * E[i][i] * E[j][j] / (E[i][i] + E[j][j]);
  nu[i][j] = 0.5 * (nu[i][i] + nu[j][j]);
  mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
  zeta[i][j] = std::sqrt(zeta[i][i] * zeta[j][j]);
  const double si = strength[i][i], sj = strength[j][j];
  strength[i][j] = (si > 0.0 && sj > 0.0) ? std::min(si, sj) : std::max(si, sj);
}

void PairIceBase::check_common(int need_dimension)
{
  const std::string &s = style_name;
  ledger = FixIceEnergy::find(lmp);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair style {} requires per-atom radius, mass, omega and torque: use atom_style "
               "sphere or bpm/sphere",
               s);
  if (need_dimension && domain->dimension != need_dimension)
    error->all(FLERR, "Pair style {} is for {}D runs only (dimension {})", s, need_dimension,
               need_dimension);
  if (force->newton_pair)
    error->all(FLERR,
               "Pair style {} requires newton_pair off, so that each owner keeps its own copy of "
               "the contact history: use 'newton off'",
               s);
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style {} needs ghost-atom velocities: use 'comm_modify vel yes'", s);

  // bonded systems: pairs with special weight 0 are skipped, and while bonded pairs are in the
  // list (special_bonds lj 1-2 weight != 0) a pair joined by an intact bond is skipped
  bonds_active = 0;
  skip_bonded = 0;
  if (atom->molecular == Atom::MOLECULAR && atom->num_bond && atom->bond_atom) {
    bonds_active = 1;
    if (force->special_lj[1] != 0.0) {
      skip_bonded = 1;
      if (force->newton_bond)
        error->all(FLERR,
                   "Pair style {}: bonded pairs are in the pair neighbour list (special_bonds lj 1-2 "
                   "weight {}), but with newton_bond on only one atom of a bond holds it, so an "
                   "intact bond cannot be told from a broken one; use 'newton off' (newton_bond off)",
                   s, force->special_lj[1]);
    }
  }

  // per-type largest radius and smallest mass, for the cutoff and the time-step check
  const int n = atom->ntypes;
  auto *rloc = new double[n + 1];
  auto *mloc = new double[n + 1];
  for (int t = 0; t <= n; t++) {
    rloc[t] = 0.0;
    mloc[t] = -DBL_MAX;
  }
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rloc[t] = std::max(rloc[t], atom->radius[i]);
    mloc[t] = std::max(mloc[t], -atom->rmass[i]);
  }
  MPI_Allreduce(rloc, maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mloc, minmass, n + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int t = 0; t <= n; t++) minmass[t] = -minmass[t];
  delete[] rloc;
  delete[] mloc;

  neighbor->add_request(this, NeighConst::REQ_SIZE);
  velocities = FixIceVelocities::use(lmp, fmt::format("Pair style {}", s).c_str());
  dt_checked = 0.0;
}

// under pair_style hybrid/overlay this style may be listed more than once: each instance keeps its
// own contact history, in stores named after its place among the instances ("_2" for the second),
// the same in every run and after read_restart
std::string PairIceBase::instance_suffix()
{
  if (force->pair == this) return "";
  std::vector<Pair *> seen;
  int mine = 0;
  for (int k = 1; k <= 1000; k++) {
    Pair *p = force->pair_match(style_name, 1, k);
    if (!p || std::find(seen.begin(), seen.end(), p) != seen.end()) break;
    seen.push_back(p);
    if (p == this) mine = k;
  }
  return (seen.size() > 1 && mine > 1) ? "_" + std::to_string(mine) : "";
}

double PairIceBase::init_one(int i, int j)
{
  if (!setflag[i][j]) mix(i, j);
  for (auto p : {std::make_pair(i, j), std::make_pair(j, i)}) {
    const int a = p.first, b = p.second;
    E[a][b] = E[i][j];
    nu[a][b] = nu[i][j];
    mu[a][b] = mu[i][j];
    strength[a][b] = strength[i][j];
    zeta[a][b] = zeta[i][j];
    Coeff &c = coeffs[a][b];
    c.E = E[i][j];
    c.nu = nu[i][j];
    c.ktr = icedem::tangential_stiffness_ratio(nu[i][j]);
    c.sqrt_ktr = std::sqrt(c.ktr);
    c.mu = mu[i][j];
    c.sigma_p = limit == PLASTIC_PRESSURE ? strength[i][j] : 0.0;
    c.K_Ic = limit == FAILURE_COEFFICIENT ? strength[i][j] : 0.0;
    c.zeta = zeta[i][j];
  }
  set_law(i, j);
  if (i != j) set_law(j, i);
  // contact reaches at most the sum of the largest radii of the two types
  return maxrad[i] + maxrad[j];
}

// The critical step over all type pairs, from the largest k_n (stiffness_bound) and the lightest atoms, is
// the smaller of two modes' contact_critical_step (core/timestep.h): normal, omega^2 = k_n/m*, damping rate
// gamma_n/m*; tangential with the rotation of solid spheres, omega^2 = k_t (1/m_i + r_i^2/I_i + 1/m_j +
// r_j^2/I_j) <= 3.5 k_t/m* (I >= 0.4 m r^2), rate <= 3.5 gamma_t/m*. Both omega and the rates grow as
// the masses shrink and k_n grows, so the bounds give a safe step. Collective: every rank decides alike.
double PairIceBase::critical_step(int *worst_i, int *worst_j)
{
  const int n = atom->ntypes;
  double worst = DBL_MAX;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      const double s = stiffness_bound(i, j);
      if (s <= 0.0 || minmass[i] <= 0.0 || minmass[j] <= 0.0) continue;
      const double meff = icedem::effective_mass(minmass[i], minmass[j]);
      const double kn = E[i][j] * s;
      const double kt = kn * icedem::tangential_stiffness_ratio(nu[i][j]);
      const double dt_n = icedem::contact_critical_step(kn / meff, icedem::dashpot(zeta[i][j], kn, meff) / meff);
      const double dt_t =
          icedem::contact_critical_step(icedem::kTangentialModeFactor * kt / meff,
                                        icedem::kTangentialModeFactor * icedem::dashpot(zeta[i][j], kt, meff) / meff);
      const double dtc = std::min(dt_n, dt_t);
      if (dtc < worst) {
        worst = dtc;
        if (worst_i) *worst_i = i;
        if (worst_j) *worst_j = j;
      }
    }
  return worst;
}

void PairIceBase::check_time_step()
{
  int wi = 1, wj = 1;
  const double worst = critical_step(&wi, &wj);
  if (update->dt > worst)
    error->all(FLERR,
               "Pair style {}: timestep {:.10g} exceeds the critical contact step {:.10g} (ratio {:.4f}) of "
               "types {} {} (stiffest pair, lightest atoms, normal and tangential modes with damping ratio "
               "{}); reduce the timestep or use pair_style keyword 'dtcheck no'",
               style_name, update->dt, worst, update->dt / worst, wi, wj, zeta[wi][wj]);
  dt_checked = update->dt;
}

// the check runs at the setup of every run (check_common clears dt_checked) and whenever the time
// step changes (fix dt/reset, a timestep command between runs): one comparison per step
void PairIceBase::watch_time_step()
{
  if (dtcheck && update->dt != dt_checked) check_time_step();
}

// the dashpots see atom->v and atom->omega, except at the setup of a run that continues the last
// evaluation, where they see the velocities of that evaluation (fix_ice_velocities.h)
void PairIceBase::prepare_velocities()
{
  vel = atom->v;
  omg = atom->omega;
  if (update->setupflag) velocities->setup_velocities(vel, omg);
}

bool PairIceBase::single_in_contact(int i, int j, double rsq, double &fforce)
{
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  fforce = 0.0;
  const double radsum = atom->radius[i] + atom->radius[j];
  if (rsq >= radsum * radsum) return false;
  return !(skip_bonded && i < atom->nlocal &&
           lists_intact_bond(i, atom->tag[j], atom->num_bond, atom->bond_type, atom->bond_atom));
}

void PairIceBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        double vals[5] = {E[i][j], nu[i][j], mu[i][j], strength[i][j], zeta[i][j]};
        fwrite(vals, sizeof(double), 5, fp);
      }
    }
}

void PairIceBase::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double vals[5];
        if (me == 0) utils::sfread(FLERR, vals, sizeof(double), 5, fp, nullptr, error);
        MPI_Bcast(vals, 5, MPI_DOUBLE, 0, world);
        E[i][j] = vals[0];
        nu[i][j] = vals[1];
        mu[i][j] = vals[2];
        strength[i][j] = vals[3];
        zeta[i][j] = vals[4];
      }
    }
}

// data files hold coefficients and atoms only: the contact history is lost (called on rank 0)
void PairIceBase::warn_history_not_written()
{
  if (history_active && comm->me == 0)
    error->warning(FLERR, "Pair style {}: write_data does not store the contact history (tangential "
                   "springs, plastic offsets{}): after read_data every contact starts afresh; use "
                   "write_restart to continue a run", style_name,
                   style_name == "ice/floe" ? ", failed and sliding state" : ", sliding state");
}

void PairIceBase::write_data(FILE *fp)
{
  warn_history_not_written();
  for (int i = 1; i <= atom->ntypes; i++)
    fmt::print(fp, "{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, E[i][i], nu[i][i], mu[i][i],
               strength[i][i], zeta[i][i]);
}

void PairIceBase::write_data_all(FILE *fp)
{
  warn_history_not_written();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) mix(i, j);
      fmt::print(fp, "{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, j, E[i][j], nu[i][j], mu[i][j],
                 strength[i][j], zeta[i][j]);
    }
}

void *PairIceBase::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "E") == 0) return (void *) E;
  if (strcmp(name, "nu") == 0) return (void *) nu;
  if (strcmp(name, "mu") == 0) return (void *) mu;
  if (strcmp(name, "zeta") == 0) return (void *) zeta;
  if (strcmp(name, "strength") == 0) return (void *) strength;
  if (strcmp(name, "overlap_bound") == 0 && allocated) {
    fill_overlap_bound();
    return (void *) overlap_bound;
  }
  if (strcmp(name, "overlap_exempt") == 0) {
    dim = 0;
    return overlap_exempt_column >= 0 ? (void *) &overlap_exempt_column : nullptr;
  }
  return nullptr;
}

double PairIceBase::memory_usage()
{
  const int n = atom->ntypes + 1;
  return static_cast<double>(n) * n * (6 * sizeof(double) + sizeof(Coeff) + sizeof(int));
}

// the overlap bound of every type pair set to one value, before a style refines it
void PairIceBase::reset_overlap_bound(double value)
{
  const int n = atom->ntypes + 1;
  memory->destroy(overlap_bound);
  memory->create(overlap_bound, n, n, "pair:overlap_bound");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) overlap_bound[i][j] = value;
}

// an advancing evaluation's events into compute ice/energy's ledger
void PairIceBase::book_events(const Events &events)
{
  ledger->add(static_cast<FixIceEnergy::Term>(plastic_term), events.plastic);
  ledger->add(FixIceEnergy::TANGENTIAL, events.slip);
  ledger->carry_springs(static_cast<FixIceEnergy::Carrier>(spring_carrier), events.spring_before,
                        events.spring_after);
}
