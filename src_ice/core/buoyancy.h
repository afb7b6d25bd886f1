// IceDEM core: submerged volume (3D sphere) and submerged area (2D disc of unit depth) of a
// particle cut by a flat water surface, their integrals (the buoyancy potential) and wetted
// surfaces; the same for column particles (vertical prisms, end of file). Pure functions, no
// LAMMPS types. Depth h is measured from the particle's lowest point up to the water line, so
// 0 <= h <= 2r for a sphere (submerged_depth()), 0 <= d <= H for a column (column_submerged_depth()).
#ifndef ICEDEM_CORE_BUOYANCY_H
#define ICEDEM_CORE_BUOYANCY_H

#include "core/constants.h"

#include <algorithm>
#include <cmath>

namespace icedem {

// pi, named apart from beam.h's kPi so both headers can meet in one translation unit

// Immersion depth h = clamp(level - (centre - r), 0, 2r) of a particle of radius r.
inline double submerged_depth(double r, double centre, double level)
{
  return std::clamp(level - centre + r, 0.0, 2.0 * r);
}

// Spherical-cap volume V = pi h^2 (3r - h) / 3 (Archimedes; CRC Standard Math. Tables, "spherical segment").
inline double cap_volume(double r, double h)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  return kPi * h * h * (3.0 * r - h) / 3.0;
}

// W(h) = int_0^h V(s) ds = pi (r h^3/3 - h^4/12): buoyancy potential / (rho_w g) of a sphere; W(2r) = (4/3) pi r^4.
inline double cap_volume_integral(double r, double h)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  return kPi * (r * h * h * h / 3.0 - h * h * h * h / 12.0);
}

// Half-angle alpha of the submerged arc, cos(alpha) = (r - h)/r, via atan2 (accurate for small h).
inline double segment_half_angle(double r, double h)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  return std::atan2(std::sqrt(h * (2.0 * r - h)), r - h);
}

// Circular-segment area A = r^2 alpha - (r - h) sqrt(h (2r - h)) (CRC tables, "circular segment").
inline double segment_area(double r, double h)
{
  if (h <= 0.0) return 0.0;
  if (h >= 2.0 * r) return kPi * r * r;
  return r * r * segment_half_angle(r, h) - (r - h) * std::sqrt(h * (2.0 * r - h));
}

// W(h) = int_0^h A(s) ds = r^3 (sin a - a cos a) - (r sin a)^3 / 3, cos a = (r - h)/r (integral of the CRC segment area); W(2r) = pi r^3.
inline double segment_area_integral(double r, double h)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  const double t = r - h;
  const double s2 = h * (2.0 * r - h);    // r^2 - t^2
  const double s = std::sqrt(s2);
  return -r * r * t * segment_half_angle(r, h) + r * r * s - s2 * s / 3.0;
}

// Submerged measure: sphere-cap volume in 3D, disc-segment area (per unit depth) in 2D.
inline double submerged_measure(int dimension, double r, double h)
{
  return dimension == 3 ? cap_volume(r, h) : segment_area(r, h);
}

// Full measure: (4/3) pi r^3 in 3D, pi r^2 in 2D.
inline double full_measure(int dimension, double r)
{
  return dimension == 3 ? 4.0 * kPi * r * r * r / 3.0 : kPi * r * r;
}

// Buoyancy potential U / (rho_w g) for an unclamped immersion d = level - centre + r:
// int_0^d Vsub, continued linearly (slope = full measure) once fully submerged, so F = -dU/dz.
inline double buoyancy_potential(int dimension, double r, double d)
{
  if (d <= 0.0) return 0.0;
  const double hm = std::min(d, 2.0 * r);
  const double w = dimension == 3 ? cap_volume_integral(r, hm) : segment_area_integral(r, hm);
  return w + (d > 2.0 * r ? full_measure(dimension, r) * (d - 2.0 * r) : 0.0);
}

// Wetted surface of a cap, S = 2 pi r h (Archimedes' hat-box theorem).
inline double cap_wetted_area(double r, double h)
{
  return 2.0 * kPi * r * std::clamp(h, 0.0, 2.0 * r);
}

// Wetted arc length of a disc, L = 2 r alpha (per unit depth this is the 2D wetted area).
inline double segment_wetted_length(double r, double h)
{
  return 2.0 * r * segment_half_angle(r, h);
}

// Wetted surface per dimension (3D cap area, 2D arc length times unit depth).
inline double wetted_surface(int dimension, double r, double h)
{
  return dimension == 3 ? cap_wetted_area(r, h) : segment_wetted_length(r, h);
}

// Largest water-plane area over a sphere's or disc's heave range, at its centre: pi r^2 (3D), the chord 2r
// per unit depth (2D); the heave stiffness is rho_w g times it (hydrostatics, d(rho_w g V_sub)/dh = rho_w g A_w).
inline double waterplane_area_max(int dimension, double r)
{
  return dimension == 3 ? kPi * r * r : 2.0 * r;
}

// ---- column particles: a vertical prism (3D) or rectangle of unit depth (2D) of height H centred on
// the particle, standing for a piece of plate; its footprint follows from its mass. ----

// Footprint A = m / (rho_i H): horizontal area in 3D, width (per unit depth) in 2D (mass of a prism).
inline double column_footprint(double mass, double rho_i, double height)
{
  return mass / (rho_i * height);
}

// Immersion depth d = clamp(level - (centre - H/2), 0, H) of a column of height H.
inline double column_submerged_depth(double height, double centre, double level)
{
  return std::clamp(level - centre + 0.5 * height, 0.0, height);
}

// Submerged measure of a prism, V = A d (3D volume; 2D area per unit depth w d), d clamped to [0, H].
inline double column_submerged_measure(double footprint, double height, double d)
{
  return footprint * std::clamp(d, 0.0, height);
}

// U / (rho_w g) = int_0^e A clamp(s, 0, H) ds = A e^2/2 (e <= H), A H (e - H/2) beyond, for an unclamped immersion e.
inline double column_buoyancy_potential(double footprint, double height, double e)
{
  if (e <= 0.0) return 0.0;
  return e <= height ? 0.5 * footprint * e * e : footprint * height * (e - 0.5 * height);
}

// Wetted surface of a column at depth d > 0: bottom plus sides, 3D A + 4 sqrt(A) d (square prism), 2D w + 2 d (per unit depth).
inline double column_wetted_surface(int dimension, double footprint, double height, double d)
{
  d = std::clamp(d, 0.0, height);
  if (d <= 0.0) return 0.0;
  return dimension == 3 ? footprint + 4.0 * std::sqrt(footprint) * d : footprint + 2.0 * d;
}

// ---- one particle in the water: what the buoyancy fixes of every engine apply ----

// The water's share of one particle: its submerged measure (volume in 3D, area per unit depth in
// 2D), its full measure, and its buoyancy potential U / (rho_w g); the force is rho_w g submerged.
struct Floatation {
  bool wet = false;    // some of it is below the water line
  double submerged = 0.0, full = 0.0, potential = 0.0;
};

// A sphere (3D) or disc (2D) of radius r centred at height centre, water line at level: the cap or
// segment below the line and the potential of the unclamped immersion level - centre + r.
inline Floatation sphere_floatation(int dimension, double r, double centre, double level)
{
  Floatation out;
  const double immersion = level - centre + r;
  if (immersion <= 0.0) return out;
  out.wet = true;
  out.submerged = submerged_measure(dimension, r, std::min(immersion, 2.0 * r));
  out.full = full_measure(dimension, r);
  out.potential = buoyancy_potential(dimension, r, immersion);
  return out;
}

// A column of mass m, ice density rho_i and height H centred at height centre: its prism below the
// water line (footprint from the mass) and the potential of the unclamped immersion level - centre + H/2.
inline Floatation column_floatation(double mass, double rho_i, double height, double centre, double level)
{
  Floatation out;
  const double immersion = level - centre + 0.5 * height;
  if (immersion <= 0.0) return out;
  const double footprint = column_footprint(mass, rho_i, height);
  out.wet = true;
  out.submerged = column_submerged_measure(footprint, height, immersion);
  out.full = footprint * height;
  out.potential = column_buoyancy_potential(footprint, height, immersion);
  return out;
}

}    // namespace icedem

#endif
