/* ----------------------------------------------------------------------
   IceDEM: bond_style ice/beam, the per-bond slot state: mapping bond-list
   entries to slots in the atoms' ICE/STORE rows, the reference state and the
   per-bond constants, breaking a bond, and the per-bond output.
   See bond_ice_beam.h (Slot) and docs/design.md ("The state stores").
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"
#include "bond_ice_beam_kernel.h"

#include "fix_ice_store.h"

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

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::IceBeamKernel;
using icedem::Vec3;

/* ----------------------------------------------------------------------
   slot of the bond (i, partner) in local atom i's bond list, -1 if absent
------------------------------------------------------------------------- */

int BondIceBeam::find_slot(int i, tagint partner, int type) const
{
  const int nb = atom->num_bond[i];
  const tagint *ba = atom->bond_atom[i];
  const int *bt = atom->bond_type[i];
  int any = -1;
  for (int m = 0; m < nb; m++) {
    if (ba[m] != partner) continue;
    if (bt[m] == type) return m;
    if (any < 0) any = m;
  }
  return any;
}

/* ----------------------------------------------------------------------
   map every bondlist entry to its slot; take the reference state of new bonds
------------------------------------------------------------------------- */

void BondIceBeam::map_slots()
{
  const int nb = neighbor->nbondlist;
  int **bl = neighbor->bondlist;
  if (nb > maxslot) {
    maxslot = nb + nb / 4 + 16;
    memory->destroy(slot);
    memory->create(slot, maxslot, "bond:slot");
  }
  const tagint *tag = atom->tag;
  double **vals = store->values;
  for (int n = 0; n < nb; n++) {
    const int i = bl[n][0], j = bl[n][1];
    const int m = find_slot(i, tag[j], bl[n][2]);
    if (m < 0)
      error->one(FLERR, "Bond style ice/beam: bond {}-{} is not in the bond list of atom {}", tag[i], tag[j],
                 tag[i]);
    slot[n] = m;
    if (bl[n][2] <= 0) continue;
    const double *st = &vals[i][m * NV];
    if (st[R0] == 0.0) {
      set_reference(n);
    } else {
      const tagint t1 = tag[i] < tag[j] ? tag[i] : tag[j], t2 = tag[i] < tag[j] ? tag[j] : tag[i];
      if (st[TAG1] != static_cast<double>(t1) || st[TAG2] != static_cast<double>(t2)) {
        set_reference(n);
        nreset++;
      } else if (refresh_constants) {
        // first mapping after init: constants from the current coefficients, same frame and L0
        double sn[NV];
        std::memcpy(sn, st, sizeof(sn));
        const int a = tag[i] < tag[j] ? i : j, b = (a == i) ? j : i;
        fill_constants(bl[n][2], a, b, sn);
        write_state(n, sn);
      }
    }
  }
  nslot = nb;
  slot_lastcall = neighbor->lastcall;
  refresh_constants = false;
}

/* ----------------------------------------------------------------------
   reference state of bondlist entry n from the current configuration,
   written to both atoms' slots where they are owned
------------------------------------------------------------------------- */

void BondIceBeam::set_reference(int n)
{
  int **bl = neighbor->bondlist;
  const int i = bl[n][0], j = bl[n][1], type = bl[n][2];
  const tagint *tag = atom->tag;
  const int a = (tag[i] < tag[j]) ? i : j;
  const int b = (a == i) ? j : i;
  double **x = atom->x;
  double **quat = atom->quat;

  double s[NV];
  for (double &v : s) v = 0.0;

  const Vec3 del{x[b][0] - x[a][0], x[b][1] - x[a][1], dim3 ? x[b][2] - x[a][2] : 0.0};
  const double L0 = icedem::norm(del);
  if (L0 <= 0.0)
    error->one(FLERR, "Bond style ice/beam: bond {}-{} has zero length at setup", tag[a], tag[b]);

  s[R0] = L0;
  if (dim3) {
    const icedem::BeamRef3 r = icedem::beam_reference_3d(del, icedem::quat_from_array(quat[a]),
                                                         icedem::quat_from_array(quat[b]),
                                                         Vec3{up[0], up[1], up[2]});
    s[D1] = r.d1.x, s[D1 + 1] = r.d1.y, s[D1 + 2] = r.d1.z;
    s[D2] = r.d2.x, s[D2 + 1] = r.d2.y, s[D2 + 2] = r.d2.z;
    s[P1] = r.p1.x, s[P1 + 1] = r.p1.y, s[P1 + 2] = r.p1.z;
    s[P2] = r.p2.x, s[P2 + 1] = r.p2.y, s[P2 + 2] = r.p2.z;
  } else {
    const double ex = del.x / L0, ey = del.y / L0;
    const double qa[4] = {quat[a][0], 0.0, 0.0, -quat[a][3]};
    const double qb[4] = {quat[b][0], 0.0, 0.0, -quat[b][3]};
    icedem::rotate_2d(qa, ex, ey, s[D1], s[D1 + 1]);
    icedem::rotate_2d(qb, ex, ey, s[D2], s[D2 + 1]);
  }
  s[TAG1] = static_cast<double>(tag[a]);
  s[TAG2] = static_cast<double>(tag[b]);
  fill_constants(type, a, b, s);
  write_state(n, s);
}

/* ----------------------------------------------------------------------
   write one bond's state to both owned atoms' slots
------------------------------------------------------------------------- */

void BondIceBeam::write_state(int n, const double *s)
{
  int **bl = neighbor->bondlist;
  const int i = bl[n][0], j = bl[n][1], type = bl[n][2];
  double **vals = store->values;
  std::memcpy(&vals[i][slot[n] * NV], s, NV * sizeof(double));
  if (j < atom->nlocal) {
    const int mj = find_slot(j, atom->tag[i], type);
    if (mj >= 0) std::memcpy(&vals[j][mj * NV], s, NV * sizeof(double));
  }
}

/* ----------------------------------------------------------------------
   stiffness, damping and failure constants of a bond of type `type` between
   particles a (lower tag) and b, from its reference length s[R0] and the
   current coefficients (so a changed bond_coeff acts from the next run on)
------------------------------------------------------------------------- */

void BondIceBeam::fill_constants(int type, int a, int b, double *s) const
{
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const double L0 = s[R0];
  icedem::Section sec;
  const double rmin = radius[a] < radius[b] ? radius[a] : radius[b];
  if (section_kind[type] == SECTION_MIN_RADIUS && rmin <= 0.0)
    error->one(FLERR, "Bond style ice/beam: bond {}-{} joins a particle of zero radius; give 'section'",
               atom->tag[a], atom->tag[b]);
  if (section_kind[type] == SECTION_RECT) sec = icedem::rect_section(sec_a[type], sec_b[type], nu[type]);
  else if (section_kind[type] == SECTION_CIRCLE) sec = icedem::circle_section(sec_a[type], nu[type]);
  else if (dim3) sec = icedem::circle_section(rmin, nu[type]);
  // 2D: a vertical section of unit depth, so the default is 1 m deep and 2 min(r_i, r_j) high
  else sec = icedem::rect_section(1.0, 2.0 * rmin, nu[type]);
  const icedem::BeamStiffness k = icedem::beam_stiffness(E[type], nu[type], sec, L0, timoshenko_flag);
  const double I1 = inertia_factor * rmass[a] * radius[a] * radius[a];
  const double I2 = inertia_factor * rmass[b] * radius[b] * radius[b];
  const icedem::BeamDamping c = icedem::beam_damping(zeta[type], k, L0, rmass[a], rmass[b], I1, I2, !dim3);
  s[KA] = k.k_a;
  s[KT] = k.k_t;
  s[KDH] = k.kd_h;
  s[KOH] = k.ko_h;
  s[KDW] = k.kd_w;
  s[KOW] = k.ko_w;
  s[CA] = c.c_a;
  s[CS] = c.c_s;
  s[CR] = c.c_r;
  s[CT] = c.c_t;
  const icedem::StressFactors f = icedem::stress_factors(sec);
  s[FA] = f.inv_A;
  s[FH] = f.h;
  s[FW] = f.w;
  s[FS] = f.shear;
  s[FT] = f.torsion;
}

/* ----------------------------------------------------------------------
   break bondlist entry n: bond type 0 in both owned atoms' lists and in the bondlist
------------------------------------------------------------------------- */

void BondIceBeam::break_bond(int n, double ratio)
{
  int **bl = neighbor->bondlist;
  const int i = bl[n][0], j = bl[n][1], type = bl[n][2];
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  bl[n][2] = 0;
  atom->bond_type[i][slot[n]] = 0;
  if (j < nlocal) {
    const int mj = find_slot(j, tag[i], type);
    if (mj >= 0) atom->bond_type[j][mj] = 0;
  }
  if (!breaks.empty() && (j < nlocal || tag[i] < tag[j])) {
    double **x = atom->x;
    const double mid[3] = {0.5 * (x[i][0] + x[j][0]), 0.5 * (x[i][1] + x[j][1]), 0.5 * (x[i][2] + x[j][2])};
    const tagint t1 = tag[i] < tag[j] ? tag[i] : tag[j];
    const tagint t2 = tag[i] < tag[j] ? tag[j] : tag[i];
    for (auto *b : breaks) b->record(static_cast<double>(t1), static_cast<double>(t2), mid, ratio);
  }
}

/* ----------------------------------------------------------------------
   number of broken bonds held by local atoms, each counted at its lower tag
------------------------------------------------------------------------- */

int BondIceBeam::nbroken_local()
{
  int count = 0;
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++)
      if (atom->bond_type[i][m] == 0 && tag[i] < atom->bond_atom[i][m]) count++;
  return count;
}

/* ----------------------------------------------------------------------
   state of bondlist entry n for compute ice/beam/local; returns 1 if this
   rank counts the bond (each bond once over all ranks), else 0
------------------------------------------------------------------------- */

int BondIceBeam::local_state(int n, double *out)
{
  if (neighbor->ago == 0 || neighbor->lastcall != slot_lastcall || neighbor->nbondlist != nslot)
    map_slots();
  int **bl = neighbor->bondlist;
  const int type = bl[n][2];
  if (type <= 0) return 0;
  const int i = bl[n][0], j = bl[n][1];
  const tagint *tag = atom->tag;
  if (!(j < atom->nlocal || tag[i] < tag[j])) return 0;
  const double *s = &store->values[i][slot[n] * NV];
  if (s[R0] == 0.0) return 0;
  const int a = tag[i] < tag[j] ? i : j, b = (a == i) ? j : i;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **quat = atom->quat;
  const bool iso = section_kind[type] != SECTION_RECT || sec_a[type] == sec_b[type];
  Eval e;
  const icedem::Rot3 ra = icedem::rotation_matrix(icedem::quat_from_array(quat[a]));
  const icedem::Rot3 rb = icedem::rotation_matrix(icedem::quat_from_array(quat[b]));
  if (dim3) {
    // without damping the velocities need not be current on ghosts: evaluate elastically
    if (damp_flag)
      evaluate<1, 1, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
    else
      evaluate<1, 0, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
  } else {
    if (damp_flag)
      evaluate<0, 1, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
    else
      evaluate<0, 0, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
  }
  out[0] = static_cast<double>(tag[a]);
  out[1] = static_cast<double>(tag[b]);
  out[2] = icedem::failure_ratio(e.stress, inv_sigma_t[type], inv_tau_s[type]);
  out[3] = e.N;
  out[4] = e.stress.Mmax;
  out[5] = e.stress.V;
  out[6] = e.T;
  return 1;
}
