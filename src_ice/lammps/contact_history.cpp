/* ----------------------------------------------------------------------
   IceDEM: per-contact history shared by ice/contact and ice/floe,
   see contact_history.h
------------------------------------------------------------------------- */

#include "contact_history.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

ContactHistory::ContactHistory(LAMMPS *lmp, const std::string &style_, const std::string &fix_id_,
                               int nhist_) :
    Pointers(lmp), nhist(nhist_), style(style_), fix_id(fix_id_)
{
}

ContactHistory::~ContactHistory()
{
  memory->sfree(hint_buf);
  memory->sfree(hint_offset);
}

static FixIceStore *find_or_add_store(LAMMPS *lmp, const std::string &style, const std::string &id,
                                      int width, const char *hint)
{
  auto *fix = lmp->modify->get_fix_by_id(id);
  if (!fix) fix = lmp->modify->add_fix(fmt::format("{} all ICE/STORE {}", id, width));
  auto *store = dynamic_cast<FixIceStore *>(fix);
  if (!store)
    lmp->error->all(FLERR, "Pair style {}: fix ID {} exists but is not an ICE/STORE fix", style, id);
  if (store->width() != width)
    lmp->error->all(FLERR, "Pair style {}: its store {} holds {} values per atom, but this run needs {}{}",
                    style, id, store->width(), width, hint);
  return store;
}

void ContactHistory::init(int maxpartner_, const std::string &instance)
{
  maxpartner = maxpartner_;
  const std::string id = fix_id + instance;
  store = find_or_add_store(lmp, style, id, maxpartner * (1 + nhist),
                            "; use the maxpartner value the store was created with (the one in the restart file)");
  state_store = find_or_add_store(lmp, style, id + "_STATE", NSTATE, "");
  full = 1;
}

void ContactHistory::begin_step(NeighList *list)
{
  const int inum = list->inum;
  if (inum + 1 > hint_noffset) {
    hint_noffset = inum + 1;
    hint_offset = static_cast<bigint *>(
        memory->srealloc(hint_offset, sizeof(bigint) * hint_noffset, "ice/contact:hint_offset"));
  }
  bigint total = 0;
  for (int ii = 0; ii < inum; ii++) {
    hint_offset[ii] = total;
    total += list->numneigh[list->ilist[ii]];
  }
  hint_offset[inum] = total;
  // hints are valid only for the list they were found in: new list (or setup) -> full step
  full = (neighbor->ago == 0 || update->setupflag) ? 1 : 0;
  if (total > hint_capacity) {
    hint_capacity = total + total / 4 + 64;
    hint_buf = static_cast<short *>(
        memory->srealloc(hint_buf, sizeof(short) * 2 * hint_capacity, "ice/contact:hints"));
    full = 1;
  }
  if (!full) return;
  for (bigint k = 0; k < 2 * total; k++) hint_buf[k] = -1;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    double *tags = tag_row(i);
    for (int s = 0; s < maxpartner && tags[s] != 0.0; s++) tags[s] = -std::fabs(tags[s]);
  }
}

void ContactHistory::end_step()
{
  const int nlocal = atom->nlocal;
  if (full) {
    for (int i = 0; i < nlocal; i++) {
      double *tags = tag_row(i);
      double *values = tags + maxpartner;
      int keep = 0;
      int s = 0;
      for (; s < maxpartner && tags[s] != 0.0; s++) {
        if (tags[s] > 0.0) {    // seen this step: keep; unseen ones have ended
          if (keep != s) {
            tags[keep] = tags[s];
            for (int k = 0; k < nhist; k++) values[keep * nhist + k] = values[s * nhist + k];
          }
          keep++;
        }
      }
      for (int k = keep; k < s; k++) tags[k] = 0.0;
    }
    // the slots moved: the hints found this step may point at the wrong slot now; they are
    // checked against the tag before use, so only a search is lost
  }
}

void ContactHistory::drop(int i, tagint partner, short &hint)
{
  double *tags = tag_row(i);
  const double want = static_cast<double>(partner);
  int s = hint;
  if (std::fabs(tags[s]) != want) s = search(tags, want);
  hint = -1;
  if (s < 0) return;
  double *values = tags + maxpartner;
  int last = s;
  while (last + 1 < maxpartner && tags[last + 1] != 0.0) {
    tags[last] = tags[last + 1];
    for (int k = 0; k < nhist; k++) values[last * nhist + k] = values[(last + 1) * nhist + k];
    last++;
  }
  tags[last] = 0.0;
}

const double *ContactHistory::find(int i, tagint partner) const
{
  if (!store || i < 0 || i >= atom->nlocal) return nullptr;
  const double *tags = tag_row(i);
  const int s = search(tags, static_cast<double>(partner));
  return s < 0 ? nullptr : tags + maxpartner + s * nhist;
}

void ContactHistory::overflow(int i)
{
  error->one(FLERR,
             "Pair style {}: atom {} is in more than {} contacts at once; raise the pair_style "
             "keyword 'maxpartner' (e.g. maxpartner {})",
             style, atom->tag[i], maxpartner, 2 * maxpartner);
}
