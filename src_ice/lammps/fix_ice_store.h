/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ICE/STORE, an internal per-atom store of a fixed number of
   doubles that travels with its atom (exchange, sort, restart).

   Syntax (created by the styles that own it, not by users):
     fix ID group ICE/STORE width

   It holds the reference state of ice/beam bonds and the contact history
   of ice/contact and ice/floe, and is the base of fix ICE/VELOCITIES.
   New atoms start with all zeros.
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_STORE_H
#define ICEDEM_FIX_ICE_STORE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixIceStore : public Fix {
 public:
  FixIceStore(class LAMMPS *, int, char **);
  ~FixIceStore() override;
  int setmask() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  int width() const { return nvalues; }
  double **values = nullptr;    // values[i][0..width-1] for every local atom i

 protected:
  // for stores of a fixed layout: 'fix ID group STYLE' with the width given by the subclass
  FixIceStore(class LAMMPS *, int, char **, int width);

 private:
  int nvalues = 0;
  void setup_store();
};

}    // namespace LAMMPS_NS

#endif
