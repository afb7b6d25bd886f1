/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: the per-bond slot state of bond_style ice/beam, engine-free, so
   that the LAMMPS and the LIGGGHTS bond styles hold the same one.

   Each bond keeps NV values (layout: ice_beam_slot.h) in the ICE/STORE row
   of its atoms, at the bond's position ("slot") in each atom's bond list.
   IceBeamSlotState maps every bond-list entry to its slot, takes the
   reference state of new bonds and the constants of every bond type, writes
   a bond's state to both owned atoms, marks broken bonds, and answers the
   per-bond questions (single(), broken count, critical-step bounds).
   The style gives it an IceBeamBonds view of the engine's arrays and an
   IceBeamLaws view of its coefficients. See docs/design.md ("The state stores").
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_BEAM_SLOT_STATE_H
#define ICEDEM_ICE_BEAM_SLOT_STATE_H

#include "bond_ice_beam_kernel.h"
#include "core/beam.h"
#include "core/beam_stability.h"
#include "ice_beam_slot.h"

#include <cstring>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// the engine's arrays one use of the slot state sees (Tag: the engine's atom ID type)
template <class Tag> struct IceBeamBonds {
  int nlocal;
  const Tag *tag;
  double **x, **quat;    // positions, orientations (2D: the angle about z in quat[0], quat[3])
  const double *radius, *rmass;
  const int *num_bond;
  Tag **bond_atom;
  int **bond_type;
  int **bondlist;    // this rank's bond list: atom 1, atom 2, type (0: broken)
  int nbondlist;
  double **values;    // the ICE/STORE rows, NV values per bond slot
};

// the coefficients and settings the per-bond constants come from
struct IceBeamLaws {
  const double *E, *nu, *zeta, *sec_a, *sec_b;    // per bond type
  const int *section_kind;                         // per bond type (IceBeamSlot::SectionKind)
  bool timoshenko, dim3;
  double inertia_factor;    // I = inertia_factor m r^2 for the damping constants
  double up[3];             // 3D: the direction that fixes the section's height axis
};

// what went wrong when the state of a bond could not be set up
struct IceBeamFault {
  enum Kind { NONE, NOT_IN_LIST, ZERO_LENGTH, ZERO_RADIUS } kind = NONE;
  long long tag1 = 0, tag2 = 0;
  explicit operator bool() const { return kind != NONE; }
  std::string message() const
  {
    const std::string bond = "bond " + std::to_string(tag1) + "-" + std::to_string(tag2);
    if (kind == NOT_IN_LIST) return bond + " is not in the bond list of atom " + std::to_string(tag1);
    if (kind == ZERO_LENGTH) return bond + " has zero length at setup";
    if (kind == ZERO_RADIUS) return bond + " joins a particle of zero radius; give 'section'";
    return "";
  }
};

template <class Tag> class IceBeamSlotState : public IceBeamSlot {
 public:
  using Bonds = IceBeamBonds<Tag>;

  // the bond list was rebuilt or changed since the last map (or nothing is mapped yet)
  bool stale(int ago, long long lastcall, int nbondlist) const
  {
    return ago == 0 || lastcall != mapped_call || nbondlist != nmapped;
  }
  void invalidate() { nmapped = -1; }

  // slot of the bond (i, partner) of type `type` in local atom i's list (of any type where that
  // one is absent: a broken bond keeps its slot with type 0), -1 if none
  static int find(const Bonds &b, int i, Tag partner, int type)
  {
    const Tag *ba = b.bond_atom[i];
    const int *bt = b.bond_type[i];
    int any = -1;
    for (int m = 0; m < b.num_bond[i]; m++) {
      if (ba[m] != partner) continue;
      if (bt[m] == type) return m;
      if (any < 0) any = m;
    }
    return any;
  }

  // Map every bond-list entry to its slot. A slot without state, or holding another bond's
  // (its IDs differ: a bond list reordered by another command), takes the reference state of
  // the current configuration; with `refresh` (the first map of a run) every other bond
  // takes its constants from the current coefficients, keeping its frame and length.
  IceBeamFault map(const Bonds &b, const IceBeamLaws &law, long long lastcall, bool refresh)
  {
    if (static_cast<int>(slot.size()) < b.nbondlist) slot.resize(b.nbondlist + b.nbondlist / 4 + 16);
    for (int n = 0; n < b.nbondlist; n++) {
      const int *e = b.bondlist[n];
      const int i = e[0], j = e[1];
      const int m = find(b, i, b.tag[j], e[2]);
      if (m < 0) return {IceBeamFault::NOT_IN_LIST, static_cast<long long>(b.tag[i]), static_cast<long long>(b.tag[j])};
      slot[n] = m;
      if (e[2] <= 0) continue;
      const double *st = &b.values[i][m * NV];
      IceBeamFault fault;
      if (st[R0] == 0.0) {
        fault = take_reference(b, law, n);
      } else if (!holds(st, b.tag[i], b.tag[j])) {
        fault = take_reference(b, law, n);
        nreset++;
      } else if (refresh) {
        double s[NV];
        std::memcpy(s, st, sizeof(s));
        const int a = first(b, i, j);
        fault = fill_constants(b, law, e[2], a, a == i ? j : i, s);
        write(b, n, s);
      }
      if (fault) return fault;
    }
    nmapped = b.nbondlist;
    mapped_call = lastcall;
    return {};
  }

  // the state of mapped bond-list entry n (in its first atom's row)
  double *state(const Bonds &b, int n) const { return &b.values[b.bondlist[n][0]][slot[n] * NV]; }
  const int *slots() const { return slot.data(); }

  // one bond's state written to both owned atoms' slots
  void write(const Bonds &b, int n, const double *s) const
  {
    const int i = b.bondlist[n][0], j = b.bondlist[n][1];
    std::memcpy(&b.values[i][slot[n] * NV], s, NV * sizeof(double));
    if (j < b.nlocal) {
      const int mj = find(b, j, b.tag[i], b.bondlist[n][2]);
      if (mj >= 0) std::memcpy(&b.values[j][mj * NV], s, NV * sizeof(double));
    }
  }

  // bond type 0 for entry n in the bond list and in both owned atoms' lists
  void mark_broken(const Bonds &b, int n) const
  {
    int *e = b.bondlist[n];
    const int i = e[0], j = e[1], type = e[2];
    e[2] = 0;
    b.bond_type[i][slot[n]] = 0;
    if (j < b.nlocal) {
      const int mj = find(b, j, b.tag[i], type);
      if (mj >= 0) b.bond_type[j][mj] = 0;
    }
  }

  // the state of the bond (i, j) of type `type` held by an owned atom of the two (no map needed),
  // nullptr if neither holds it set up
  static const double *state_of(const Bonds &b, int i, int j, int type)
  {
    for (const int owner : {i, j}) {
      const int other = owner == i ? j : i;
      if (owner < 0 || owner >= b.nlocal) continue;
      const int m = find(b, owner, b.tag[other], type);
      if (m < 0) continue;
      const double *s = &b.values[owner][m * NV];
      return s[R0] == 0.0 ? nullptr : s;
    }
    return nullptr;
  }

  // broken bonds held by owned atoms, each counted at its lower ID
  static int count_broken(const Bonds &b)
  {
    int count = 0;
    for (int i = 0; i < b.nlocal; i++)
      for (int m = 0; m < b.num_bond[i]; m++)
        if (b.bond_type[i][m] == 0 && b.tag[i] < b.bond_atom[i][m]) count++;
    return count;
  }

  // This rank's share of the critical step: the largest, over owned atoms, of the sums over their
  // bonds of omega^2 and of the damping rate (core/beam_stability.h); out = {omega^2, rate}.
  void step_bounds(const Bonds &b, int nall, double inertia_factor, bool dim3, double out[2]) const
  {
    std::vector<double> w2(2 * static_cast<size_t>(nall > 0 ? nall : 1), 0.0);
    for (int n = 0; n < b.nbondlist; n++) {
      if (b.bondlist[n][2] <= 0) continue;
      const int i = b.bondlist[n][0], j = b.bondlist[n][1];
      const double *s = state(b, n);
      if (s[R0] == 0.0) continue;
      const int a = first(b, i, j), c = (a == i) ? j : i;
      const double Ia = inertia_factor * b.rmass[a] * b.radius[a] * b.radius[a];
      const double Ic = inertia_factor * b.rmass[c] * b.radius[c] * b.radius[c];
      const double lam = icedem::bond_omega2(IceBeamKernel::stiffness_of(s), s[R0], b.rmass[a], b.rmass[c], Ia, Ic, !dim3);
      const double gam =
          icedem::bond_damping_rate(IceBeamKernel::damping_of(s), s[R0], b.rmass[a], b.rmass[c], Ia, Ic, !dim3);
      for (const int k2 : {i, j}) {
        if (k2 >= b.nlocal) continue;
        w2[2 * k2] += lam;
        w2[2 * k2 + 1] += gam;
      }
    }
    out[0] = out[1] = 0.0;
    for (int k = 0; k < b.nlocal; k++) {
      if (w2[2 * k] > out[0]) out[0] = w2[2 * k];
      if (w2[2 * k + 1] > out[1]) out[1] = w2[2 * k + 1];
    }
  }

  // slots found holding another bond's state since the last call
  long long take_resets()
  {
    const long long r = nreset;
    nreset = 0;
    return r;
  }

  double memory_bytes() const { return static_cast<double>(slot.capacity()) * sizeof(int); }

 private:
  std::vector<int> slot;    // bond-list entry -> slot in its first atom's bond list
  int nmapped = -1;
  long long mapped_call = -1, nreset = 0;

  static int first(const Bonds &b, int i, int j) { return b.tag[i] < b.tag[j] ? i : j; }

  static bool holds(const double *s, Tag ti, Tag tj)
  {
    const Tag t1 = ti < tj ? ti : tj, t2 = ti < tj ? tj : ti;
    return s[TAG1] == static_cast<double>(t1) && s[TAG2] == static_cast<double>(t2);
  }

  // reference state of entry n from the current configuration: length, the bond direction (and in
  // 3D the section's height axis) in each particle's body frame, the IDs, the constants
  IceBeamFault take_reference(const Bonds &b, const IceBeamLaws &law, int n) const
  {
    const int i = b.bondlist[n][0], j = b.bondlist[n][1];
    const int a = first(b, i, j), c = (a == i) ? j : i;
    double s[NV] = {};
    const double *xa = b.x[a], *xc = b.x[c];
    const icedem::Vec3 del{xc[0] - xa[0], xc[1] - xa[1], law.dim3 ? xc[2] - xa[2] : 0.0};
    const double L0 = icedem::norm(del);
    if (L0 <= 0.0) return {IceBeamFault::ZERO_LENGTH, static_cast<long long>(b.tag[a]), static_cast<long long>(b.tag[c])};
    s[R0] = L0;
    if (law.dim3) {
      const icedem::BeamRef3 r = icedem::beam_reference_3d(del, icedem::quat_from_array(b.quat[a]),
                                                           icedem::quat_from_array(b.quat[c]),
                                                           icedem::Vec3{law.up[0], law.up[1], law.up[2]});
      const icedem::Vec3 *axes[4] = {&r.d1, &r.d2, &r.p1, &r.p2};
      const int at[4] = {D1, D2, P1, P2};
      for (int k = 0; k < 4; k++) s[at[k]] = axes[k]->x, s[at[k] + 1] = axes[k]->y, s[at[k] + 2] = axes[k]->z;
    } else {
      // the bond direction in each body frame: rotated back by the particle's angle
      const double qa[4] = {b.quat[a][0], 0.0, 0.0, -b.quat[a][3]};
      const double qc[4] = {b.quat[c][0], 0.0, 0.0, -b.quat[c][3]};
      icedem::rotate_2d(qa, del.x / L0, del.y / L0, s[D1], s[D1 + 1]);
      icedem::rotate_2d(qc, del.x / L0, del.y / L0, s[D2], s[D2 + 1]);
    }
    s[TAG1] = static_cast<double>(b.tag[a]);
    s[TAG2] = static_cast<double>(b.tag[c]);
    const IceBeamFault fault = fill_constants(b, law, b.bondlist[n][2], a, c, s);
    if (!fault) write(b, n, s);
    return fault;
  }

  // stiffness, damping and failure constants of a bond of type `type` between particles a (lower
  // ID) and c, from its length s[R0] and the current coefficients (a changed bond_coeff acts
  // from the next run on)
  static IceBeamFault fill_constants(const Bonds &b, const IceBeamLaws &law, int type, int a, int c, double *s)
  {
    const double L0 = s[R0];
    const double rmin = b.radius[a] < b.radius[c] ? b.radius[a] : b.radius[c];
    const int kind = law.section_kind[type];
    if (kind == SECTION_MIN_RADIUS && rmin <= 0.0)
      return {IceBeamFault::ZERO_RADIUS, static_cast<long long>(b.tag[a]), static_cast<long long>(b.tag[c])};
    icedem::Section sec;
    if (kind == SECTION_RECT) sec = icedem::rect_section(law.sec_a[type], law.sec_b[type], law.nu[type]);
    else if (kind == SECTION_CIRCLE) sec = icedem::circle_section(law.sec_a[type], law.nu[type]);
    else if (law.dim3) sec = icedem::circle_section(rmin, law.nu[type]);
    // 2D: a vertical section of unit depth, so the default is 1 m deep and 2 min(r_i, r_j) high
    else sec = icedem::rect_section(1.0, 2.0 * rmin, law.nu[type]);
    const icedem::BeamStiffness k = icedem::beam_stiffness(law.E[type], law.nu[type], sec, L0, law.timoshenko);
    const double I1 = law.inertia_factor * b.rmass[a] * b.radius[a] * b.radius[a];
    const double I2 = law.inertia_factor * b.rmass[c] * b.radius[c] * b.radius[c];
    const icedem::BeamDamping d = icedem::beam_damping(law.zeta[type], k, L0, b.rmass[a], b.rmass[c], I1, I2, !law.dim3);
    const icedem::StressFactors f = icedem::stress_factors(sec);
    const double values[] = {k.k_a, k.k_t, k.kd_h, k.ko_h, k.kd_w, k.ko_w, d.c_a, d.c_s, d.c_r, d.c_t,
                             f.inv_A, f.h, f.w, f.shear, f.torsion};
    static_assert(FT - KA + 1 == sizeof(values) / sizeof(double), "slot layout: KA ... FT are consecutive");
    std::memcpy(s + KA, values, sizeof(values));
    return {};
  }
};

}    // namespace LAMMPS_NS

#endif
