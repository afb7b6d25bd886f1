/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: per-contact history shared by pair styles ice/contact and ice/floe
   (bookkeeping, not a style).

   Two fix ICE/STORE per-atom stores, created by the pair style:
   * <ID>_STATE, NSTATE values per atom: for ice/floe ridging, the plan
     area lost in the last step and still to be converted into thickness;
   * <ID>, maxpartner * (1 + nhist) values per atom: maxpartner partner tags
     (as doubles, exact; filled slots first, 0 ends the list), then maxpartner
     blocks of nhist values, block s belonging to tag s.

   Each owned atom keeps its own copy of every contact it is in. A contact's
   values are computed once per step from the lower-tag atom's side and
   written to both copies (newton_pair off), so the copies are bit-identical
   on every rank; they migrate with their atoms and go into restart files.

   Finding a contact: each neighbour-list entry (i, jj) keeps hints, the slot
   of the pair in i's and in j's row; a hint is checked against the tag, so a
   stale one costs only a search. Ending a contact: a listed pair that no
   longer overlaps and has a valid hint is removed at once. On the step after
   each neighbour-list build and at setup, when hints are unknown, the classic
   scheme runs instead: all tags are marked unseen, touched ones are marked
   seen, unseen ones are dropped at the end of the step.

   The velocities the dashpots see at the setup of a continued run come from
   fix ICE/VELOCITIES (fix_ice_velocities.h), shared with the other styles.
------------------------------------------------------------------------- */

#ifndef ICEDEM_CONTACT_HISTORY_H
#define ICEDEM_CONTACT_HISTORY_H

#include "fix_ice_store.h"
#include "pointers.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {

class ContactHistory : protected Pointers {
 public:
  static constexpr int NSTATE = 1;
  static constexpr int PENDING_AREA = 0;    // ice/floe ridging: plan area still to convert

  ContactHistory(class LAMMPS *, const std::string &style, const std::string &fix_id, int nhist);
  ~ContactHistory() override;

  // find or create the stores (call from init_style); checks their widths. 'instance' ends the
  // stores' IDs, so that several instances of a style (hybrid/overlay) keep separate histories
  void init(int maxpartner, const std::string &instance = "");

  // before the pair loop: prepare the hints of the pair's list; at setup and after a list
  // build, mark every stored contact of the owned atoms unseen (full bookkeeping)
  void begin_step(class NeighList *list);
  // after the pair loop: with full bookkeeping drop the unseen contacts
  void end_step();

  // values of i's contact with partner tag, created zeroed if new, marked seen; 'hint' is the
  // slot this list entry found last time. Stops with an error naming the maxpartner keyword
  // when i's slots are full.
  double *touch(int i, tagint partner, short &hint)
  {
    double *tags = tag_row(i);
    const double want = static_cast<double>(partner);
    const int h = hint;
    if (h >= 0 && std::fabs(tags[h]) == want) {
      tags[h] = want;
      return tags + maxpartner + h * nhist;
    }
    int found = search(tags, want);
    if (found < 0) {
      found = used_slots(tags);
      if (found == maxpartner) overflow(i);
      double *values = tags + maxpartner + found * nhist;
      for (int k = 0; k < nhist; k++) values[k] = 0.0;
    }
    tags[found] = want;
    hint = static_cast<short>(found);
    return tags + maxpartner + found * nhist;
  }

  // start loading j's row while the pair's geometry is computed
  void prefetch(int j, short hint) const
  {
    const double *tags = store->values[j];
    __builtin_prefetch(tags);
    if (hint >= 0) __builtin_prefetch(tags + maxpartner + hint * nhist, 1);
  }

  // a listed pair that does not overlap: if this entry held a contact, it has ended
  void release(int i, tagint partner, short &hint)
  {
    if (hint >= 0) drop(i, partner, hint);
  }

  // per neighbour-list entry (i, jj): the hints for i's and j's rows, 2 per entry
  short *hints(int ii) { return hint_buf + 2 * hint_offset[ii]; }

  // per-atom state column k of owned atom i (see NSTATE)
  double &state(int i, int k) { return state_store->values[i][k]; }

  // values of i's contact with partner tag, or nullptr (read only, for single())
  const double *find(int i, tagint partner) const;

  int nhist = 0;
  int maxpartner = 0;

 private:
  std::string style, fix_id;
  FixIceStore *store = nullptr, *state_store = nullptr;
  short *hint_buf = nullptr;
  bigint *hint_offset = nullptr;
  bigint hint_capacity = 0;
  int hint_noffset = 0;
  int full = 1;    // this step: full bookkeeping (mark unseen, drop unseen)

  double *tag_row(int i) const { return store->values[i]; }
  int search(const double *tags, double want) const
  {
    // fixed-length scan without early exit: no data-dependent branches to mispredict
    int found = -1;
    for (int s = 0; s < maxpartner; s++) found = (std::fabs(tags[s]) == want) ? s : found;
    return found;
  }
  int used_slots(const double *tags) const
  {
    int used = 0;
    for (int s = 0; s < maxpartner; s++) used += (tags[s] != 0.0);
    return used;
  }
  void drop(int i, tagint partner, short &hint);
  [[noreturn]] void overflow(int i);
};

}    // namespace LAMMPS_NS

#endif
