/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: the per-contact history of pair_style ice/contact
   (bookkeeping, not a style), in a fix ICE/STORE the pair style creates:
   maxpartner * (1 + nhist) values per atom, maxpartner partner tags (as
   doubles, exact; filled slots first, 0 ends the list), then maxpartner
   blocks of nhist values, block s belonging to tag s. The layout of the
   LAMMPS adapter's store.

   Each owned atom keeps its own copy of every contact it is in; a contact's
   values are computed once per step from the lower-tag atom's side and
   written to both copies (newton_pair off), so the copies agree on every
   rank; they migrate with their atoms and go into restart files.

   Every step, the classic scheme: all stored contacts of the owned atoms
   are marked unseen (tag negated) before the pair loop, touched ones are
   marked seen, unseen ones are dropped after it. (The LAMMPS adapter runs
   this scheme at setup and after each neighbour-list build and keeps
   per-list-entry hints in between, a speed-up only.)
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_CONTACT_HISTORY_H
#define ICEDEM_LIGGGHTS_CONTACT_HISTORY_H

#include "fix_ice_store.h"
#include "pointers.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {

class ContactHistory : protected Pointers {
 public:
  ContactHistory(class LAMMPS *, const std::string &style, const std::string &fix_id, int nhist);

  // find or create the store (call from init_style); checks its width
  void init(int maxpartner);
  // before the pair loop: mark every stored contact of the owned atoms unseen
  void begin_step();
  // after the pair loop: drop the unseen contacts
  void end_step();
  // values of owned atom i's contact with partner tag, created zeroed if new, marked seen; an error
  // naming the maxpartner keyword when i's slots are full
  double *touch(int i, int partner);
  // values of i's contact with partner tag, or nullptr (read only)
  const double *find(int i, int partner) const;

  int nhist = 0;
  int maxpartner = 0;

 private:
  std::string style, fix_id;
  FixIceStore *store = nullptr;
  int slot_of(const double *tags, double want) const
  {
    for (int s = 0; s < maxpartner && tags[s] != 0.0; s++)
      if (std::fabs(tags[s]) == want) return s;
    return -1;
  }
};

}    // namespace LAMMPS_NS

#endif
