/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: fix ICE/STORE, an internal per-atom store of a
   fixed number of doubles that travels with its atom (exchange, sort,
   restart), as in the LAMMPS adapter: the contact history of pair_style
   ice/contact, and the base of fix ICE/VELOCITIES. New atoms start with
   all zeros.

     fix ID group ICE/STORE width      (created by the styles that own it)
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_STORE_H
#define ICEDEM_LIGGGHTS_FIX_ICE_STORE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixIceStore : public Fix {
 public:
  static constexpr const char *STYLE = "ICE/STORE";
  FixIceStore(class LAMMPS *, int, char **);
  ~FixIceStore();
  int setmask() { return 0; }
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  double memory_usage();

  int width() const { return nvalues; }
  double **values = nullptr;    // values[i][0..width-1] for every local atom i

 protected:
  // 'fix ID group STYLE' with the width given by the subclass
  FixIceStore(class LAMMPS *, int, char **, int width);

 private:
  int nvalues = 0;
  void setup_store();
};

}    // namespace LAMMPS_NS

#endif
