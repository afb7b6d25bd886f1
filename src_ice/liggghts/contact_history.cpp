/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: the contact history, see contact_history.h
------------------------------------------------------------------------- */

#include "contact_history.h"

#include "ice_compat.h"

#include "atom.h"
#include "modify.h"

#include <algorithm>

using namespace LAMMPS_NS;
using namespace icedem_liggghts;

ContactHistory::ContactHistory(LAMMPS *lmp, const std::string &style_name, const std::string &id, int n) :
    Pointers(lmp), nhist(n), style(style_name), fix_id(id)
{
}

void ContactHistory::init(int partners)
{
  maxpartner = partners;
  const int width = maxpartner * (1 + nhist);
  Fix *fix = modify->find_fix_id(fix_id.c_str());
  if (!fix) {
    std::string id = fix_id, group = "all", kind = FixIceStore::STYLE, w = std::to_string(width);
    char *args[4] = {&id[0], &group[0], &kind[0], &w[0]};
    modify->add_fix(4, args);
    fix = modify->find_fix_id(fix_id.c_str());
  }
  store = dynamic_cast<FixIceStore *>(fix);
  if (!store) fail(lmp, FLERR, "Pair style {}: fix ID {} exists but is not an {} fix", style, fix_id, FixIceStore::STYLE);
  if (store->width() != width)
    fail(lmp, FLERR, "Pair style {}: its contact history {} holds {} values per atom, but maxpartner {} needs {} "
         "(a restart written with another maxpartner: give that value)", style, fix_id, store->width(), maxpartner,
         width);
}

void ContactHistory::begin_step()
{
  for (int i = 0; i < atom->nlocal; i++) {
    double *tags = store->values[i];
    for (int s = 0; s < maxpartner && tags[s] != 0.0; s++) tags[s] = -std::fabs(tags[s]);
  }
}

void ContactHistory::end_step()
{
  for (int i = 0; i < atom->nlocal; i++) {
    double *tags = store->values[i];
    double *values = tags + maxpartner;
    int kept = 0;
    for (int s = 0; s < maxpartner && tags[s] != 0.0; s++) {
      if (tags[s] < 0.0) continue;
      if (kept != s) {
        tags[kept] = tags[s];
        std::copy(values + s * nhist, values + (s + 1) * nhist, values + kept * nhist);
      }
      kept++;
    }
    for (int s = kept; s < maxpartner && tags[s] != 0.0; s++) tags[s] = 0.0;
  }
}

double *ContactHistory::touch(int i, int partner)
{
  double *tags = store->values[i];
  const double want = static_cast<double>(partner);
  int s = slot_of(tags, want);
  if (s < 0) {
    s = 0;
    while (s < maxpartner && tags[s] != 0.0) s++;
    if (s == maxpartner)
      fail_one(lmp, FLERR, "Pair style {}: atom {} touches more than maxpartner = {} others; raise the pair_style "
               "keyword maxpartner", style, atom->tag[i], maxpartner);
    std::fill(tags + maxpartner + s * nhist, tags + maxpartner + (s + 1) * nhist, 0.0);
  }
  tags[s] = want;
  return tags + maxpartner + s * nhist;
}

const double *ContactHistory::find(int i, int partner) const
{
  const double *tags = store->values[i];
  const int s = slot_of(tags, static_cast<double>(partner));
  return s < 0 ? nullptr : tags + maxpartner + s * nhist;
}
