// The per-bond slot state of ice/beam (lammps/ice_beam_slot_state.h), which both engines' bond
// styles hold, on a hand-made three-atom bond view: mapping, reference state, constants, resets,
// faults, breaking, and the critical-step bounds.

#include "lammps/ice_beam_slot_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using LAMMPS_NS::IceBeamBonds;
using LAMMPS_NS::IceBeamFault;
using LAMMPS_NS::IceBeamLaws;
using LAMMPS_NS::IceBeamSlot;
using State = LAMMPS_NS::IceBeamSlotState<int>;

namespace {

constexpr int NV = IceBeamSlot::NV;

// Atom 0 (ID 20) is bonded to atom 1 (ID 10, 1 m away along -x) and atom 2 (ID 30, 2 m along +y).
// The bond list holds each bond once, from atom 0 (newton_bond off, all atoms owned).
struct Scene {
  int tag[3] = {20, 10, 30};
  double x_[3][3] = {{0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 2.0, 0.0}};
  double q_[3][4] = {{1.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  double radius[3] = {0.5, 0.5, 0.5};
  double rmass[3] = {2.0, 1.0, 1.0};
  int num_bond[3] = {2, 1, 1};
  int atom_[3][2] = {{10, 30}, {20, 0}, {20, 0}};
  int type_[3][2] = {{1, 1}, {1, 0}, {1, 0}};
  int list_[2][3] = {{0, 1, 1}, {0, 2, 1}};
  std::vector<double> store = std::vector<double>(3 * 2 * NV, 0.0);
  double *x[3], *quat[3], *values[3];
  int *bond_atom[3], *bond_type[3], *bondlist[2];
  double E[2] = {0.0, 1.0e9}, nu[2] = {0.0, 0.3}, zeta[2] = {0.0, 0.0}, sec[2] = {0.0, 0.0};
  int kind[2] = {0, IceBeamSlot::SECTION_MIN_RADIUS};

  Scene()
  {
    for (int k = 0; k < 3; k++) {
      x[k] = x_[k];
      quat[k] = q_[k];
      values[k] = &store[k * 2 * NV];
      bond_atom[k] = atom_[k];
      bond_type[k] = type_[k];
    }
    for (int n = 0; n < 2; n++) bondlist[n] = list_[n];
  }
  IceBeamBonds<int> view(int nbondlist = 2)
  {
    return {3, tag, x, quat, radius, rmass, num_bond, bond_atom, bond_type, bondlist, nbondlist, values};
  }
  IceBeamLaws law() const { return {E, nu, zeta, sec, sec, kind, false, true, 0.4, {0.0, 0.0, 1.0}}; }
};

}    // namespace

TEST(BeamSlotState, FindPrefersTheBondTypeThenAnySlotOfThePartner)
{
  Scene sc;
  sc.type_[0][1] = 0;    // the bond 20-30 broken: its slot keeps type 0
  const auto b = sc.view();
  EXPECT_EQ(State::find(b, 0, 10, 1), 0);
  EXPECT_EQ(State::find(b, 0, 30, 1), 1);    // no type-1 slot for 30: the broken one
  EXPECT_EQ(State::find(b, 0, 99, 1), -1);
}

TEST(BeamSlotState, NewBondsTakeTheirReferenceStateOnBothOwnedAtoms)
{
  Scene sc;
  State st;
  const auto b = sc.view();
  EXPECT_TRUE(st.stale(5, 7, 2));
  ASSERT_FALSE(st.map(b, sc.law(), 7, false));
  EXPECT_FALSE(st.stale(5, 7, 2));
  EXPECT_TRUE(st.stale(0, 7, 2));    // a neighbour-list build
  EXPECT_TRUE(st.stale(5, 8, 2));
  EXPECT_TRUE(st.stale(5, 7, 1));

  const double *s0 = st.state(b, 0), *s1 = st.state(b, 1);
  EXPECT_DOUBLE_EQ(s0[IceBeamSlot::R0], 1.0);
  EXPECT_DOUBLE_EQ(s1[IceBeamSlot::R0], 2.0);
  // particle 1 is the lower ID: 10 (atom 1), so the direction 1 -> 2 is +x in its body frame
  EXPECT_EQ(s0[IceBeamSlot::TAG1], 10.0);
  EXPECT_EQ(s0[IceBeamSlot::TAG2], 20.0);
  EXPECT_DOUBLE_EQ(s0[IceBeamSlot::D1], 1.0);
  EXPECT_DOUBLE_EQ(s0[IceBeamSlot::D2], 1.0);
  // the same state in the partner's row
  for (int k = 0; k < NV; k++) EXPECT_EQ(sc.values[1][k], s0[k]) << k;
  for (int k = 0; k < NV; k++) EXPECT_EQ(sc.values[2][k], s1[k]) << k;
  // the default section in 3D: a circle of radius min(r_i, r_j), k_a = E A / L0
  const double A = M_PI * 0.25;
  EXPECT_NEAR(s0[IceBeamSlot::KA], 1.0e9 * A / 1.0, 1e-6 * 1.0e9 * A);
  EXPECT_NEAR(s1[IceBeamSlot::KA], 1.0e9 * A / 2.0, 1e-6 * 1.0e9 * A);
  EXPECT_NEAR(s0[IceBeamSlot::FA], 1.0 / A, 1e-12 / A);
}

TEST(BeamSlotState, RefreshKeepsLengthAndFrameButTakesNewCoefficients)
{
  Scene sc;
  State st;
  ASSERT_FALSE(st.map(sc.view(), sc.law(), 1, false));
  const double ka = st.state(sc.view(), 0)[IceBeamSlot::KA];
  sc.x_[1][0] = -1.5;    // stretched after the reference was taken
  sc.E[1] *= 2.0;
  st.invalidate();
  ASSERT_FALSE(st.map(sc.view(), sc.law(), 2, true));
  const double *s = st.state(sc.view(), 0);
  EXPECT_DOUBLE_EQ(s[IceBeamSlot::R0], 1.0);
  EXPECT_NEAR(s[IceBeamSlot::KA], 2.0 * ka, 1e-9 * ka);
  EXPECT_EQ(sc.values[1][IceBeamSlot::KA], s[IceBeamSlot::KA]);
  EXPECT_EQ(st.take_resets(), 0);
}

TEST(BeamSlotState, ASlotHoldingAnotherBondIsSetUpAfreshAndCounted)
{
  Scene sc;
  State st;
  ASSERT_FALSE(st.map(sc.view(), sc.law(), 1, false));
  sc.values[0][IceBeamSlot::TAG1] = 30.0;    // as if the list had been reordered
  sc.x_[1][0] = -1.5;
  st.invalidate();
  ASSERT_FALSE(st.map(sc.view(), sc.law(), 2, false));
  EXPECT_EQ(st.take_resets(), 1);
  EXPECT_EQ(st.take_resets(), 0);
  EXPECT_DOUBLE_EQ(st.state(sc.view(), 0)[IceBeamSlot::R0], 1.5);
  EXPECT_EQ(st.state(sc.view(), 0)[IceBeamSlot::TAG1], 10.0);
}

TEST(BeamSlotState, FaultsNameTheBond)
{
  {
    Scene sc;
    sc.atom_[0][0] = 11;    // atom 0's list does not hold its bond to 10
    State st;
    const IceBeamFault f = st.map(sc.view(), sc.law(), 1, false);
    EXPECT_EQ(f.kind, IceBeamFault::NOT_IN_LIST);
    EXPECT_EQ(f.message(), "bond 20-10 is not in the bond list of atom 20");
  }
  {
    Scene sc;
    sc.x_[1][0] = 0.0;
    State st;
    const IceBeamFault f = st.map(sc.view(), sc.law(), 1, false);
    EXPECT_EQ(f.kind, IceBeamFault::ZERO_LENGTH);
    EXPECT_EQ(f.message(), "bond 10-20 has zero length at setup");
  }
  {
    Scene sc;
    sc.radius[2] = 0.0;
    State st;
    const IceBeamFault f = st.map(sc.view(), sc.law(), 1, false);
    EXPECT_EQ(f.kind, IceBeamFault::ZERO_RADIUS);
    EXPECT_EQ(f.tag1, 20);
    EXPECT_EQ(f.tag2, 30);
  }
}

TEST(BeamSlotState, BreakingMarksTheBondInTheListAndOnBothAtomsCountedOnce)
{
  Scene sc;
  State st;
  const auto b = sc.view();
  ASSERT_FALSE(st.map(b, sc.law(), 1, false));
  EXPECT_EQ(State::count_broken(b), 0);
  st.mark_broken(b, 0);
  EXPECT_EQ(sc.list_[0][2], 0);
  EXPECT_EQ(sc.type_[0][0], 0);
  EXPECT_EQ(sc.type_[1][0], 0);
  EXPECT_EQ(sc.type_[0][1], 1);
  EXPECT_EQ(State::count_broken(b), 1);
  // single(): the state is still found through the broken slot
  EXPECT_EQ(State::state_of(b, 0, 1, 1), st.state(b, 0));
  EXPECT_EQ(State::state_of(b, 1, 0, 1), &sc.values[1][0]);
  EXPECT_EQ(State::state_of(b, 5, 6, 1), nullptr);
}

TEST(BeamSlotState, StepBoundsSumEachAtomsBonds)
{
  Scene sc;
  State st;
  const auto b = sc.view();
  ASSERT_FALSE(st.map(b, sc.law(), 1, false));
  auto omega2 = [&](int n, int a, int c) {
    const double *s = st.state(b, n);
    const icedem::BeamStiffness k = LAMMPS_NS::IceBeamKernel::stiffness_of(s);
    const double Ia = 0.4 * sc.rmass[a] * 0.25, Ic = 0.4 * sc.rmass[c] * 0.25;
    return icedem::bond_omega2(k, s[IceBeamSlot::R0], sc.rmass[a], sc.rmass[c], Ia, Ic, false);
  };
  double out[2];
  st.step_bounds(b, 3, 0.4, true, out);
  // atom 0 carries both bonds; atoms 1 and 2 one each
  const double w0 = omega2(0, 1, 0) + omega2(1, 0, 2);
  EXPECT_GT(w0, omega2(0, 1, 0));
  EXPECT_NEAR(out[0], std::fmax(w0, std::fmax(omega2(0, 1, 0), omega2(1, 0, 2))), 1e-12 * w0);
  EXPECT_EQ(out[1], 0.0);    // no damping
}
