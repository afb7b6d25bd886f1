/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: bond_style ice/beam, its per-bond slot state: mapping, reference state, breaking, local output (see bond_ice_beam.h).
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

/* ---------------------------------------------------------------------- */

int BondIceBeam::find_slot(int i, int partner, int type) const
{
  int any = -1;
  for (int m = 0; m < atom->num_bond[i]; m++) {
    if (atom->bond_atom[i][m] != partner) continue;
    if (atom->bond_type[i][m] == type) return m;
    if (any < 0) any = m;
  }
  return any;
}

void BondIceBeam::map_slots()
{
  const int nb = neighbor->nbondlist;
  int **bl = neighbor->bondlist;
  if (nb > maxslot) {
    maxslot = nb + nb / 4 + 16;
    memory->destroy(slot);
    memory->create(slot, maxslot, "bond:slot");
  }
  const int *tag = atom->tag;
  for (int n = 0; n < nb; n++) {
    const int i = bl[n][0], j = bl[n][1];
    const int m = find_slot(i, tag[j], bl[n][2]);
    if (m < 0) fail_one(lmp, FLERR, "{}: bond {}-{} is not in the bond list of atom {}", STYLE, tag[i], tag[j], tag[i]);
    slot[n] = m;
    if (bl[n][2] <= 0) continue;
    const double *st = &store->values[i][m * NV];
    const int t1 = tag[i] < tag[j] ? tag[i] : tag[j], t2 = tag[i] < tag[j] ? tag[j] : tag[i];
    if (st[R0] == 0.0 || st[TAG1] != t1 || st[TAG2] != t2) {
      set_reference(n);
    } else if (refresh_constants) {
      // first mapping of a run: constants from the current coefficients, same frame and L0
      double sn[NV];
      std::memcpy(sn, st, sizeof(sn));
      fill_constants(bl[n][2], tag[i] < tag[j] ? i : j, tag[i] < tag[j] ? j : i, sn);
      write_state(n, sn);
    }
  }
  nslot = nb;
  slot_lastcall = neighbor->lastcall;
  refresh_constants = false;
}

void BondIceBeam::set_reference(int n)
{
  int **bl = neighbor->bondlist;
  const int i = bl[n][0], j = bl[n][1];
  const int *tag = atom->tag;
  const int a = tag[i] < tag[j] ? i : j, b = (a == i) ? j : i;
  double **x = atom->x, **quat = orient->quat();
  double s[NV] = {};
  const Vec3 del{x[b][0] - x[a][0], x[b][1] - x[a][1], dim3 ? x[b][2] - x[a][2] : 0.0};
  const double L0 = icedem::norm(del);
  if (L0 <= 0.0) fail_one(lmp, FLERR, "{}: bond {}-{} has zero length at setup", STYLE, tag[a], tag[b]);
  s[R0] = L0;
  if (dim3) {
    const icedem::BeamRef3 r = icedem::beam_reference_3d(del, icedem::quat_from_array(quat[a]),
                                                         icedem::quat_from_array(quat[b]), Vec3{up[0], up[1], up[2]});
    const Vec3 *axes[4] = {&r.d1, &r.d2, &r.p1, &r.p2};
    const int at[4] = {D1, D2, P1, P2};
    for (int k = 0; k < 4; k++) s[at[k]] = axes[k]->x, s[at[k] + 1] = axes[k]->y, s[at[k] + 2] = axes[k]->z;
  } else {
    // the bond direction in each body frame: rotated back by the particle's angle
    const double qa[4] = {quat[a][0], 0.0, 0.0, -quat[a][3]}, qb[4] = {quat[b][0], 0.0, 0.0, -quat[b][3]};
    icedem::rotate_2d(qa, del.x / L0, del.y / L0, s[D1], s[D1 + 1]);
    icedem::rotate_2d(qb, del.x / L0, del.y / L0, s[D2], s[D2 + 1]);
  }
  s[TAG1] = tag[a];
  s[TAG2] = tag[b];
  fill_constants(bl[n][2], a, b, s);
  write_state(n, s);
}

void BondIceBeam::write_state(int n, const double *s)
{
  int **bl = neighbor->bondlist;
  const int i = bl[n][0], j = bl[n][1];
  std::memcpy(&store->values[i][slot[n] * NV], s, NV * sizeof(double));
  if (j < atom->nlocal) {
    const int mj = find_slot(j, atom->tag[i], bl[n][2]);
    if (mj >= 0) std::memcpy(&store->values[j][mj * NV], s, NV * sizeof(double));
  }
}

// the constants of a bond of type 'type' between a (lower ID) and b from its length s[R0]
void BondIceBeam::fill_constants(int type, int a, int b, double *s) const
{
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double L0 = s[R0], rmin = std::fmin(radius[a], radius[b]);
  if (section_kind[type] == SECTION_MIN_RADIUS && rmin <= 0.0)
    fail_one(lmp, FLERR, "{}: bond {}-{} joins a particle of zero radius; give 'section'", STYLE, atom->tag[a],
             atom->tag[b]);
  icedem::Section sec;
  if (section_kind[type] == SECTION_RECT) sec = icedem::rect_section(sec_a[type], sec_b[type], nu[type]);
  else if (section_kind[type] == SECTION_CIRCLE) sec = icedem::circle_section(sec_a[type], nu[type]);
  else if (dim3) sec = icedem::circle_section(rmin, nu[type]);
  else sec = icedem::rect_section(1.0, 2.0 * rmin, nu[type]);    // 2D: 1 m deep, 2 min(r_i, r_j) high
  const icedem::BeamStiffness k = icedem::beam_stiffness(E[type], nu[type], sec, L0, timoshenko_flag);
  const double I1 = inertia_factor * rmass[a] * radius[a] * radius[a];
  const double I2 = inertia_factor * rmass[b] * radius[b] * radius[b];
  const icedem::BeamDamping c = icedem::beam_damping(zeta[type], k, L0, rmass[a], rmass[b], I1, I2, !dim3);
  const icedem::StressFactors fs = icedem::stress_factors(sec);
  const double values[] = {k.k_a, k.k_t, k.kd_h, k.ko_h, k.kd_w, k.ko_w, c.c_a, c.c_s, c.c_r, c.c_t,
                           fs.inv_A, fs.h, fs.w, fs.shear, fs.torsion};
  std::memcpy(s + KA, values, sizeof(values));    // KA ... FT are consecutive (ice_beam_slot.h)
  static_assert(FT - KA + 1 == sizeof(values) / sizeof(double), "slot layout KA..FT");
}

// bond type 0 in the bondlist and in both owned atoms' lists; each break told once to the listeners
void BondIceBeam::break_bond(int n, double ratio)
{
  int **bl = neighbor->bondlist;
  const int i = bl[n][0], j = bl[n][1], type = bl[n][2];
  bl[n][2] = 0;
  atom->bond_type[i][slot[n]] = 0;
  if (j < atom->nlocal) {
    const int mj = find_slot(j, atom->tag[i], type);
    if (mj >= 0) atom->bond_type[j][mj] = 0;
  }
  const int *tag = atom->tag;
  if (!breaks.empty() && (j < atom->nlocal || tag[i] < tag[j])) {
    double **x = atom->x;
    const double mid[3] = {0.5 * (x[i][0] + x[j][0]), 0.5 * (x[i][1] + x[j][1]), 0.5 * (x[i][2] + x[j][2])};
    for (auto *b : breaks) b->record(std::fmin(tag[i], tag[j]), std::fmax(tag[i], tag[j]), mid, ratio);
  }
}

int BondIceBeam::nbroken_local()
{
  int count = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++)
      if (atom->bond_type[i][m] == 0 && atom->tag[i] < atom->bond_atom[i][m]) count++;
  return count;
}

// one row of compute ice/beam/local; each bond counted once over all ranks
int BondIceBeam::local_state(int n, double *out)
{
  if (neighbor->ago == 0 || neighbor->lastcall != slot_lastcall || neighbor->nbondlist != nslot) map_slots();
  int **bl = neighbor->bondlist;
  const int type = bl[n][2], i = bl[n][0], j = bl[n][1];
  const int *tag = atom->tag;
  if (type <= 0 || !(j < atom->nlocal || tag[i] < tag[j])) return 0;
  const double *s = &store->values[i][slot[n] * NV];
  if (s[R0] == 0.0) return 0;
  const int a = tag[i] < tag[j] ? i : j, b = (a == i) ? j : i;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **quat = orient->quat();
  const bool iso = section_kind[type] != SECTION_RECT || sec_a[type] == sec_b[type];
  IceBeamKernel::Eval e;
  if (dim3) {
    const icedem::Rot3 ra = icedem::rotation_matrix(icedem::quat_from_array(quat[a]));
    const icedem::Rot3 rb = icedem::rotation_matrix(icedem::quat_from_array(quat[b]));
    // without damping the ghosts' velocities need not be current: evaluate elastically
    if (damp_flag) IceBeamKernel::evaluate<1, 1, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
    else IceBeamKernel::evaluate<1, 0, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
  } else {
    if (damp_flag) IceBeamKernel::evaluate<0, 1, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
    else IceBeamKernel::evaluate<0, 0, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
  }
  const double row[NLOCAL_OUT] = {static_cast<double>(tag[a]), static_cast<double>(tag[b]),
                                  icedem::failure_ratio(e.stress, 1.0 / sigma_t[type], 1.0 / tau_s[type]),
                                  e.N, e.stress.Mmax, e.stress.V, e.T};
  std::memcpy(out, row, sizeof(row));
  return 1;
}
