// IceDEM core: mathematical constants shared by the physics laws (no LAMMPS types).
#ifndef ICEDEM_CORE_CONSTANTS_H
#define ICEDEM_CORE_CONSTANTS_H

namespace icedem {

static constexpr double kPi = 3.14159265358979323846;

// I = k m r^2: moment-of-inertia factors of a solid sphere (2/5) and a solid disc (1/2), the two
// the engine's integrators use (fix nve/sphere, nve/bpm/sphere and their disc option)
static constexpr double kSphereInertia = 0.4;
static constexpr double kDiscInertia = 0.5;

}    // namespace icedem

#endif
