// Thin vector helpers over GLM that state the frame rules once.
//
// Positions, directions and normals all use GLM vectors; what differs is how a transform
// applies to them, so that rule lives here and nowhere else:
//   transformPoint   p' = M p        (w = 1, divided by w when M is projective)
//   transformVector  v' = M3 v       (upper 3x3, no translation)
//   transformNormal  n' = N n        with N = normalMatrix(M) = inverse transpose of M3
// Names carry their frame: pEye, nEye, eyeFromModel (composition reads right to left).
#pragma once

#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace shadelab {

template <typename T>
using Vec2 = glm::vec<2, T, glm::defaultp>;
template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <typename T>
using Vec4 = glm::vec<4, T, glm::defaultp>;
template <typename T>
using Mat3 = glm::mat<3, 3, T, glm::defaultp>;
template <typename T>
using Mat4 = glm::mat<4, 4, T, glm::defaultp>;

template <typename T>
inline Vec3<T> transformPoint(const Mat4<T>& m, const Vec3<T>& p) {
  const Vec4<T> q = m * Vec4<T>(p, T(1));
  return q.w == T(1) ? Vec3<T>(q) : Vec3<T>(q) / q.w;
}

template <typename T>
inline Vec3<T> transformVector(const Mat4<T>& m, const Vec3<T>& v) {
  return Mat3<T>(m) * v;
}

// The matrix that carries normals with M: the inverse transpose of M's upper 3x3.
template <typename T>
inline Mat3<T> normalMatrix(const Mat4<T>& m) {
  return glm::transpose(glm::inverse(Mat3<T>(m)));
}

template <typename T>
inline Vec3<T> transformNormal(const Mat3<T>& normalFromModel, const Vec3<T>& n) {
  return normalFromModel * n;
}

// Normalises through a guarded inverse square root: a zero (or denormal-length) vector comes
// back as exactly zero instead of NaN, so a degenerate normal lights as "no direction".
template <typename T>
inline Vec3<T> normalizeOrZero(const Vec3<T>& v) {
  const T len2 = glm::dot(v, v);
  if (!(len2 > std::numeric_limits<T>::min())) return Vec3<T>(T(0));
  return v * (T(1) / std::sqrt(len2));
}

// pow(max(x, 0), s) with GL's 0^0 = 1.
template <typename T>
inline T powClamped(T x, T s) {
  x = x > T(0) ? x : T(0);
  if (s == T(0)) return T(1);
  return std::pow(x, s);
}

template <typename T>
inline T clamp01(T x) {
  return x < T(0) ? T(0) : (x > T(1) ? T(1) : x);
}

template <typename T>
inline Vec3<T> clamp01(const Vec3<T>& c) {
  return Vec3<T>(clamp01(c.x), clamp01(c.y), clamp01(c.z));
}

}  // namespace shadelab

namespace shadelab {

// cos of an angle in degrees, exact at the angles the spot test meets at its boundaries
// (0 and 90 degrees), so `cos(angle) >= cos(cutoff)` holds exactly on a 90-degree cone's plane.
template <typename T>
inline T cosDegrees(T degrees) {
  if (degrees == T(0)) return T(1);
  if (degrees == T(90)) return T(0);
  if (degrees == T(180)) return T(-1);
  return T(std::cos(double(degrees) * 3.14159265358979323846 / 180.0));
}

}  // namespace shadelab
