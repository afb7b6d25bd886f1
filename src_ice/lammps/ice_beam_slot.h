/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: the layout of one ice/beam bond slot in the ICE/STORE row of its
   atom (values per bond: NV). Engine-free, so that the LAMMPS and the
   LIGGGHTS bond styles share the evaluation of one bond
   (bond_ice_beam_kernel.h).
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_BEAM_SLOT_H
#define ICEDEM_ICE_BEAM_SLOT_H

namespace LAMMPS_NS {

struct IceBeamSlot {
  enum Slot {
    R0 = 0,          // reference length; 0 = not set yet
    D1 = 1,          // bond direction in body frame of particle 1 (3D: 3, 2D: 2 values)
    D2 = 4,          // ... of particle 2
    P1 = 7,          // section height axis in body frame of particle 1 (3D only)
    P2 = 10,         // ... of particle 2
    KA = 13,         // EA/L0
    KT = 14,         // GJ/L0
    KDH = 15,        // bending constants, height plane (2D: the one plane)
    KOH = 16,
    KDW = 17,        // bending constants, width plane
    KOW = 18,
    CA = 19,         // damping: axial, symmetric (shear), antisymmetric (bending), torsion
    CS = 20,
    CR = 21,
    CT = 22,
    FA = 23,         // failure constants: 1/A, c_h/I_h, c_w/I_w, alpha_s/A, c_t/J
    FH = 24,
    FW = 25,
    FS = 26,
    FT = 27,
    TAG1 = 28,       // atom IDs of particles 1 and 2: a slot whose IDs do not match the bond
    TAG2 = 29,       //   (a bond list reordered by another command) is set up afresh
    NV = 30
  };
  // section of a bond type (an int per type, as restart files store it). SECTION_MIN_RADIUS: in
  // 3D a circle of radius min(r_i, r_j), in 2D a rectangle 1 m deep and 2 min(r_i, r_j) high
  enum SectionKind { SECTION_MIN_RADIUS = 0, SECTION_CIRCLE = 1, SECTION_RECT = 2 };
};

}    // namespace LAMMPS_NS

#endif
