/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: the contact loop of the pair styles ice/contact and ice/floe
   (PairIceBase::contact_loop), included by their .cpp files only.

   For every listed pair: the contact test (r < r_i + r_j), the end of a
   contact that no longer touches, the bonded-pair rule, the lower-ID order
   (docs/design.md, "The lower-tag rule"), the history rows of both owners;
   then the style's law, and the scatter of its force and torques, the
   counters and the energy and virial tallies.
------------------------------------------------------------------------- */

#ifndef ICEDEM_PAIR_ICE_LOOP_H
#define ICEDEM_PAIR_ICE_LOOP_H

#include "pair_ice_base.h"

#include "contact_history.h"
#include "fix_ice_energy.h"
#include "intact_bond.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>

namespace LAMMPS_NS {

template <bool HISTORY, bool BONDS, bool TORQUE, bool DIM3, class Law>
PairIceBase::Counts PairIceBase::contact_loop(Law law)
{
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  Counts counts;
  Events events;

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  if (HISTORY) history->begin_step(list);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    short *hint = HISTORY ? history->hints(ii) : nullptr;
    if (HISTORY)    // start loading the rows of i's current contact partners
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (j < nlocal && hint[2 * jj + 1] >= 0) history->prefetch(j, hint[2 * jj + 1]);
      }
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx0 = x[i][0] - x[j][0], dy0 = x[i][1] - x[j][1];
      const double dz0 = DIM3 ? x[i][2] - x[j][2] : 0.0;
      const double rsq = DIM3 ? dx0 * dx0 + dy0 * dy0 + dz0 * dz0 : dx0 * dx0 + dy0 * dy0;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) {
        if (HISTORY) {
          history->release(i, tag[j], hint[2 * jj]);
          if (j < nlocal) history->release(j, tag[i], hint[2 * jj + 1]);
        }
        continue;
      }
      if (BONDS && excluded(i, j, jlist[jj])) continue;
      if (tag[i] == tag[j]) continue;
      if (HISTORY && j < nlocal) history->prefetch(j, hint[2 * jj + 1]);

      const Touch t = touch_of<HISTORY, DIM3>(i, j, rsq, HISTORY ? hint + 2 * jj : nullptr);
      const Action act = law(t);
      scatter<TORQUE, DIM3>(t, act, j < nlocal, f, torque);
      if (ledger) tally_dissipation<TORQUE>(t, act, j < nlocal, events);
      // a contact with a ghost is counted by both owners: half each
      const double w = j < nlocal ? 1.0 : 0.5;
      counts.contacts += w;
      if (act.marked) counts.marked += w;
      if (act.sliding) counts.sliding += w;
      if (evflag) ev_tally_xyz(i, j, nlocal, 0, act.energy, 0.0, act.f.x, act.f.y, act.f.z, t.d.x, t.d.y, t.d.z);
    }
  }
  if (HISTORY) history->end_step();
  if (ledger && !update->setupflag) book_events(events);
  return counts;
}

// the bonded-pair rule: a pair whose special weight is 0, or (skip_bonded) joined by an intact
// bond, has no contact (jentry: the neighbour-list entry with its special bits)
ICEDEM_HOT bool PairIceBase::excluded(int i, int j, int jentry) const
{
  const int sb = (jentry >> SBBITS) & 3;
  if (sb && force->special_lj[sb] == 0.0) return true;
  return skip_bonded && lists_intact_bond(i, atom->tag[j], atom->num_bond, atom->bond_type, atom->bond_atom);
}

// the touching pair (i, j) seen from its lower-ID atom a, so that every owner does the same
// arithmetic, with the history rows of both owners (hint: the entry's two row hints)
template <bool HISTORY, bool DIM3>
ICEDEM_HOT PairIceBase::Touch PairIceBase::touch_of(int i, int j, double rsq, short *hint)
{
  double **x = atom->x;
  const tagint *tag = atom->tag;
  Touch t;
  t.i = i;
  t.j = j;
  t.swap = tag[i] > tag[j];
  t.a = t.swap ? j : i;
  t.b = t.swap ? i : j;
  t.rsq = rsq;
  t.d = icedem::Vec3{x[t.a][0] - x[t.b][0], x[t.a][1] - x[t.b][1], DIM3 ? x[t.a][2] - x[t.b][2] : 0.0};
  if (HISTORY) {
    t.hi = history->touch(i, tag[j], hint[0]);
    if (j < atom->nlocal) t.hj = history->touch(j, tag[i], hint[1]);
  }
  return t;
}

// a contact's force and torques on its atoms: act.f and act.tq_a on a, -act.f and act.tq_b on b
// (i is a unless t.swap; j only where it is owned, newton off)
template <bool TORQUE, bool DIM3>
ICEDEM_HOT void PairIceBase::scatter(const Touch &t, const Action &act, bool j_owned, double **f, double **torque)
{
  const icedem::Vec3 &fvec = act.f;
  const double sgn = t.swap ? -1.0 : 1.0;
  const int i = t.i, j = t.j;
  f[i][0] += sgn * fvec.x;
  f[i][1] += sgn * fvec.y;
  if (DIM3) f[i][2] += sgn * fvec.z;
  const icedem::Vec3 &ti = t.swap ? act.tq_b : act.tq_a;
  const icedem::Vec3 &tj = t.swap ? act.tq_a : act.tq_b;
  if (TORQUE) {
    if (DIM3) icedem::add_to_array(torque[i], ti);
    else torque[i][2] += ti.z;
  }
  if (!j_owned) return;
  f[j][0] -= sgn * fvec.x;
  f[j][1] -= sgn * fvec.y;
  if (DIM3) f[j][2] -= sgn * fvec.z;
  if (TORQUE) {
    if (DIM3) icedem::add_to_array(torque[j], tj);
    else torque[j][2] += tj.z;
  }
}

// compute ice/energy: the dashpots' forces and torques on the owned atoms of the pair, and its
// events, counted by the owner of the lower-ID atom (i is it, or j is owned too)
template <bool TORQUE>
void PairIceBase::tally_dissipation(const Touch &t, const Action &act, bool j_owned, Events &events)
{
  const double sgn = t.swap ? -1.0 : 1.0;
  const icedem::Vec3 fdn = sgn * act.f_damp_n, fdt = sgn * act.f_damp_t;
  ledger->add_work(FixIceEnergy::WORK_NORMAL, t.i, fdn, icedem::Vec3{});
  if (TORQUE) ledger->add_work(FixIceEnergy::WORK_TANGENTIAL, t.i, fdt, t.swap ? act.tq_damp_b : act.tq_damp_a);
  if (j_owned) {
    ledger->add_work(FixIceEnergy::WORK_NORMAL, t.j, -1.0 * fdn, icedem::Vec3{});
    if (TORQUE) ledger->add_work(FixIceEnergy::WORK_TANGENTIAL, t.j, -1.0 * fdt, t.swap ? act.tq_damp_a : act.tq_damp_b);
  }
  if (j_owned || !t.swap) {
    events.plastic += act.plastic_work;
    events.slip += act.slip_work;
    events.spring_before += act.spring_before;
    events.spring_after += act.spring_after;
  }
}

}    // namespace LAMMPS_NS

#endif
