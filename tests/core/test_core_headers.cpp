// Every core header compiles together in one translation unit (no clashing names), and the
// shared constant is pi.
#include "core/beam.h"
#include "core/beam_section.h"
#include "core/beam_stability.h"
#include "core/block_contact.h"
#include "core/buoyancy.h"
#include "core/constants.h"
#include "core/contact.h"
#include "core/floe_contact.h"
#include "core/drag.h"
#include "core/drag_particle.h"
#include "core/floe.h"
#include "core/orientation.h"
#include "core/timestep.h"
#include "core/vec3.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(CoreHeaders, SharedPiIsPi)
{
  EXPECT_DOUBLE_EQ(icedem::kPi, std::acos(-1.0));
}

// undamped: dt = 2/omega, so omega^2 = k/m = 4 gives 1 (the contact styles' limit)
TEST(CoreHeaders, UndampedCriticalStepIsTwoOverOmega)
{
  EXPECT_DOUBLE_EQ(icedem::critical_step(4.0, 0.0), 1.0);
}
