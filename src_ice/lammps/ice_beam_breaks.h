/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: how bond_style ice/beam and the fixes that record its breaks
   talk, without either including the other: the bond style reports each
   break to every IceBreakListener (fix ice/beam/breaks), and a listener asks
   the bond style, an IceBreakSource, for the bonds broken so far.
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_BEAM_BREAKS_H
#define ICEDEM_ICE_BEAM_BREAKS_H

namespace LAMMPS_NS {

class IceBreakListener {
 public:
  // one break, on the rank that counts it: the atom IDs (ID 1 < ID 2), the bond's midpoint, and
  // its stress ratio at failure
  virtual void record(double tag1, double tag2, const double *mid, double ratio) = 0;

 protected:
  ~IceBreakListener() = default;    // never deleted through this interface
};

class IceBreakSource {
 public:
  // broken bonds owned by this rank, each counted once over all ranks
  virtual int nbroken_local() = 0;

 protected:
  ~IceBreakSource() = default;    // never deleted through this interface
};

}    // namespace LAMMPS_NS

#endif
