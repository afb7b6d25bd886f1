// IceDEM core: small 3-vector and unit-quaternion helpers (no LAMMPS types).
// Quaternions are (w, x, y, z), as in LAMMPS atom_style bpm/sphere.
#ifndef ICEDEM_CORE_VEC3_H
#define ICEDEM_CORE_VEC3_H

#include <cmath>

// Functions called once per bond or contact per step (kernels, the loops' helpers): forced
// inline (GCC/Clang), so splitting a loop into named pieces costs no call.
#if defined(__GNUC__)
#define ICEDEM_HOT inline __attribute__((always_inline))
#else
#define ICEDEM_HOT inline
#endif

namespace icedem {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

constexpr Vec3 operator+(const Vec3 &a, const Vec3 &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3 &a, const Vec3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3 &a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3 &a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3 &a, double s) { return s * a; }
constexpr double dot(const Vec3 &a, const Vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3 &a, const Vec3 &b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3 &a) { return std::sqrt(dot(a, a)); }
inline Vec3 from_array(const double *v) { return {v[0], v[1], v[2]}; }
inline void add_to_array(double *v, const Vec3 &a)
{
  v[0] += a.x;
  v[1] += a.y;
  v[2] += a.z;
}

struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

inline Quat quat_from_array(const double *q) { return {q[0], q[1], q[2], q[3]}; }
constexpr Quat conj(const Quat &q) { return {q.w, -q.x, -q.y, -q.z}; }
// Hamilton product a*b
constexpr Quat operator*(const Quat &a, const Quat &b)
{
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
// v' = q v q^*: body frame -> space frame for the orientation q
constexpr Vec3 rotate(const Quat &q, const Vec3 &v)
{
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
// v = q^* v' q: space frame -> body frame
constexpr Vec3 rotate_inverse(const Quat &q, const Vec3 &v) { return rotate(conj(q), v); }

}    // namespace icedem

#endif
