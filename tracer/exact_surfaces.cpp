#include "tracer/exact_surfaces.h"

#include <algorithm>
#include <cmath>

namespace shadelab::tracer {

namespace {

double horner(const double* c, int n, double x) {
  double y = c[n];
  for (int i = n - 1; i >= 0; --i) y = y * x + c[i];
  return y;
}

// The single sign change of a polynomial that is monotonic on [a, b], by bisection down to
// adjacent doubles: slower than Newton but it cannot leave the bracket or stall.
double bisect(const double* c, int n, double a, double b, double fa) {
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    if (!(m > a && m < b)) break;
    const double fm = horner(c, n, m);
    if (fm == 0.0) return m;
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

void pushRoot(double* roots, int* count, double x) {
  if (*count > 0 && roots[*count - 1] == x) return;
  roots[(*count)++] = x;
}

// Sorted roots t0 <= t1 of a t^2 + b t + c = 0 (a != 0) without cancellation.
int solveQuadratic(double a, double b, double c, double* t0, double* t1) {
  if (a == 0.0) {
    if (b == 0.0) return 0;
    *t0 = *t1 = -c / b;
    return 1;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return 0;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double r0 = q / a, r1 = q != 0.0 ? c / q : r0;
  if (r0 > r1) std::swap(r0, r1);
  *t0 = r0;
  *t1 = r1;
  return 2;
}

// An orthonormal pair perpendicular to the unit vector n.
void orthonormalBasis(const glm::dvec3& n, glm::dvec3* e1, glm::dvec3* e2) {
  const glm::dvec3 helper = std::abs(n.x) < 0.6   ? glm::dvec3(1, 0, 0)
                            : std::abs(n.y) < 0.6 ? glm::dvec3(0, 1, 0)
                                                  : glm::dvec3(0, 0, 1);
  *e1 = glm::normalize(glm::cross(n, helper));
  *e2 = glm::cross(n, *e1);
}

}  // namespace

int polynomialRootsInInterval(const double* cIn, int n, double lo, double hi, double* roots) {
  double c[5];
  for (int i = 0; i <= n; ++i) c[i] = cIn[i];
  while (n > 0 && c[n] == 0.0) --n;
  if (n <= 0 || !(lo <= hi)) return 0;
  if (n == 1) {
    const double x = -c[0] / c[1];
    if (x >= lo && x <= hi) {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  // The derivative's roots cut [lo, hi] into pieces on which the polynomial is monotonic, so
  // each piece holds at most one root, bracketed by a sign change (or hit exactly).
  double d[4];
  for (int i = 0; i < n; ++i) d[i] = double(i + 1) * c[i + 1];
  double critical[4];
  const int nc = polynomialRootsInInterval(d, n - 1, lo, hi, critical);
  double edges[6];
  int ne = 0;
  edges[ne++] = lo;
  for (int i = 0; i < nc; ++i)
    if (critical[i] > edges[ne - 1]) edges[ne++] = critical[i];
  if (hi > edges[ne - 1]) edges[ne++] = hi;
  int count = 0;
  double fa = horner(c, n, edges[0]);
  for (int i = 0; i + 1 < ne; ++i) {
    const double a = edges[i], b = edges[i + 1];
    const double fb = horner(c, n, b);
    if (fa == 0.0)
      pushRoot(roots, &count, a);
    else if (fb != 0.0 && ((fa < 0.0) != (fb < 0.0)))
      pushRoot(roots, &count, bisect(c, n, a, b, fa));
    if (fb == 0.0 && i + 2 == ne) pushRoot(roots, &count, b);
    fa = fb;
  }
  return std::min(count, n);
}

int intersectSphere(const glm::dvec3& center, double radius, const RayD& ray, double tMin, double tMax,
                    SurfaceRoot roots[kMaxSurfaceRoots]) {
  const double len = std::sqrt(glm::dot(ray.direction, ray.direction));
  if (!(len > 0.0)) return 0;
  const glm::dvec3 dir = ray.direction / len;
  // Re-centre on the point of the ray nearest the centre: the discriminant then comes from a
  // short vector, not from the difference of two large squares.
  const glm::dvec3 toCenter = center - ray.origin;
  const double b = glm::dot(toCenter, dir);
  const glm::dvec3 offset = toCenter - b * dir;  // centre minus the nearest point
  const double disc = radius * radius - glm::dot(offset, offset);
  if (disc < 0.0) return 0;
  const double s = std::sqrt(disc);
  int n = 0;
  for (double unitT : {b - s, b + s}) {
    const double t = unitT / len;
    if (!(t >= tMin && t <= tMax)) continue;
    if (n > 0 && roots[n - 1].t == t) continue;
    SurfaceRoot& r = roots[n++];
    r.t = t;
    r.normal = (t * ray.direction - toCenter) / radius;
  }
  return n;
}

int intersectCylinder(const glm::dvec3& center, const glm::dvec3& axis, double radius, double height,
                      const RayD& ray, double tMin, double tMax, SurfaceRoot roots[kMaxSurfaceRoots]) {
  const glm::dvec3 w = ray.origin - center;
  const glm::dvec3 wPerp = w - glm::dot(w, axis) * axis;
  const glm::dvec3 dPerp = ray.direction - glm::dot(ray.direction, axis) * axis;
  const double a = glm::dot(dPerp, dPerp);
  if (!(a > 0.0)) return 0;  // parallel to the axis: the lateral surface is never crossed
  // Nearest approach of the projected ray to the axis, then +- the half chord.
  const double tc = -glm::dot(wPerp, dPerp) / a;
  const glm::dvec3 q = wPerp + tc * dPerp;
  const double disc = radius * radius - glm::dot(q, q);
  if (disc < 0.0) return 0;
  const double s = std::sqrt(disc / a);
  int n = 0;
  for (double t : {tc - s, tc + s}) {
    if (!(t >= tMin && t <= tMax)) continue;
    const glm::dvec3 p = w + t * ray.direction;
    const double h = glm::dot(p, axis);
    if (!(std::abs(h) <= 0.5 * height)) continue;
    if (n > 0 && roots[n - 1].t == t) continue;
    SurfaceRoot& r = roots[n++];
    r.t = t;
    r.normal = (p - h * axis) / radius;
  }
  return n;
}

int intersectTorus(const glm::dvec3& center, const glm::dvec3& axis, double majorRadius, double minorRadius,
                   const RayD& ray, double tMin, double tMax, SurfaceRoot roots[kMaxSurfaceRoots]) {
  const double R = majorRadius, r = minorRadius;
  glm::dvec3 e1, e2;
  orthonormalBasis(axis, &e1, &e2);
  // Local frame: the axis is +z, the centre is the origin.
  const glm::dvec3 w = ray.origin - center;
  const glm::dvec3 oLocal(glm::dot(w, e1), glm::dot(w, e2), glm::dot(w, axis));
  const glm::dvec3 dLocal(glm::dot(ray.direction, e1), glm::dot(ray.direction, e2),
                          glm::dot(ray.direction, axis));
  const double len = std::sqrt(glm::dot(dLocal, dLocal));
  if (!(len > 0.0)) return 0;
  const glm::dvec3 du = dLocal / len;
  // Re-centre on the ray's point nearest the centre, so the quartic's coefficients are of the
  // torus's own size wherever the ray started: p(s) = o0 + s du with o0 . du = 0.
  const double s0 = -glm::dot(oLocal, du);
  const glm::dvec3 o0 = oLocal + s0 * du;
  const double o0Len2 = glm::dot(o0, o0);
  const double bound = R + r;
  if (o0Len2 > bound * bound) return 0;
  // (|p|^2 + R^2 - r^2)^2 = 4 R^2 (px^2 + py^2), with |p|^2 = s^2 + |o0|^2.
  const double k = o0Len2 + R * R - r * r;
  const double ax = du.x * du.x + du.y * du.y;
  const double bx = o0.x * du.x + o0.y * du.y;
  const double cx = o0.x * o0.x + o0.y * o0.y;
  const double fourR2 = 4.0 * R * R;
  const double c[5] = {k * k - fourR2 * cx, -2.0 * fourR2 * bx, 2.0 * k - fourR2 * ax, 0.0, 1.0};
  const double sLimit = std::sqrt(std::max(0.0, bound * bound - o0Len2)) * (1.0 + 1e-12) + 1e-300;
  const double sLo = std::max(-sLimit, tMin * len - s0);
  const double sHi = std::min(sLimit, tMax * len - s0);
  if (!(sLo <= sHi)) return 0;
  double sRoots[4];
  const int ns = polynomialRootsInInterval(c, 4, sLo, sHi, sRoots);
  auto implicitAndSlope = [&](double s, double* f, glm::dvec3* grad) {
    const glm::dvec3 p = o0 + s * du;
    const double g = glm::dot(p, p) + R * R - r * r;
    const double rho2 = p.x * p.x + p.y * p.y;
    *f = g * g - fourR2 * rho2;
    *grad = 4.0 * g * p - 2.0 * fourR2 * glm::dvec3(p.x, p.y, 0.0);
  };
  int n = 0;
  for (int i = 0; i < ns; ++i) {
    double s = sRoots[i];
    // Newton on the unexpanded implicit; a step is kept only if it improves |f|.
    for (int it = 0; it < 2; ++it) {
      double f, fNew;
      glm::dvec3 grad, gradNew;
      implicitAndSlope(s, &f, &grad);
      const double slope = glm::dot(grad, du);
      if (!(slope != 0.0)) break;
      const double sNew = s - f / slope;
      implicitAndSlope(sNew, &fNew, &gradNew);
      if (!(std::abs(fNew) < std::abs(f))) break;
      s = sNew;
    }
    const double t = (s0 + s) / len;
    if (!(t >= tMin && t <= tMax)) continue;
    if (n > 0 && roots[n - 1].t >= t) continue;
    const glm::dvec3 p = o0 + s * du;
    const double g = glm::dot(p, p) + R * R - r * r;
    const glm::dvec3 nLocal = g * p - 2.0 * R * R * glm::dvec3(p.x, p.y, 0.0);
    SurfaceRoot& out = roots[n++];
    out.t = t;
    out.normal = nLocal.x * e1 + nLocal.y * e2 + nLocal.z * axis;
  }
  return n;
}

int intersectBilinear(const glm::dvec3& p00, const glm::dvec3& p10, const glm::dvec3& p11,
                      const glm::dvec3& p01, const RayD& ray, double tMin, double tMax,
                      SurfaceRoot roots[kMaxSurfaceRoots]) {
  // Work relative to p00 so far-away patches keep their digits.
  const glm::dvec3 o = ray.origin - p00;
  const glm::dvec3& d = ray.direction;
  const glm::dvec3 eu = p10 - p00, ev = p01 - p00, euv = (p11 - p00) - eu - ev;
  const double dLen = std::sqrt(glm::dot(d, d));
  if (!(dLen > 0.0)) return 0;
  // Two planes that contain the ray: the patch point on both is on the ray. Each plane gives
  // a + b u + c v + e u v = 0; eliminating v leaves a quadratic in u.
  glm::dvec3 n1, n2;
  orthonormalBasis(d / dLen, &n1, &n2);
  const double a1 = -glm::dot(o, n1), b1 = glm::dot(eu, n1), c1 = glm::dot(ev, n1), e1 = glm::dot(euv, n1);
  const double a2 = -glm::dot(o, n2), b2 = glm::dot(eu, n2), c2 = glm::dot(ev, n2), e2 = glm::dot(euv, n2);
  const double qa = b2 * e1 - e2 * b1;
  const double qb = a2 * e1 + b2 * c1 - c2 * b1 - e2 * a1;
  const double qc = a2 * c1 - c2 * a1;
  double u0, u1;
  const double scale = std::max({std::abs(qa), std::abs(qb), std::abs(qc)});
  if (!(scale > 0.0)) return 0;
  const int nu = std::abs(qa) <= 1e-14 * scale ? solveQuadratic(0.0, qb, qc, &u0, &u1)
                                               : solveQuadratic(qa, qb, qc, &u0, &u1);
  constexpr double kEdge = 1e-10;  // shared edges: neither neighbour may leave a crack
  struct Candidate {
    double t, u, v;
  };
  Candidate cand[2];
  int nCand = 0;
  for (int i = 0; i < nu; ++i) {
    double u = i == 0 ? u0 : u1;
    if (i == 1 && u1 == u0) break;
    if (!(u >= -kEdge && u <= 1.0 + kEdge)) continue;
    const double den1 = c1 + e1 * u, den2 = c2 + e2 * u;
    double v;
    if (std::abs(den1) >= std::abs(den2)) {
      if (den1 == 0.0) continue;
      v = -(a1 + b1 * u) / den1;
    } else {
      v = -(a2 + b2 * u) / den2;
    }
    // Newton on P(u, v) - o - t d = 0 in (u, v, t): one or two steps clean up the digits the
    // elimination lost.
    double t = glm::dot(eu * u + ev * v + euv * (u * v) - o, d) / (dLen * dLen);
    for (int it = 0; it < 2; ++it) {
      const glm::dvec3 F = eu * u + ev * v + euv * (u * v) - o - t * d;
      const glm::dvec3 Pu = eu + v * euv, Pv = ev + u * euv;
      const glm::dmat3 J(Pu, Pv, -d);
      const double det = glm::determinant(J);
      if (!(std::abs(det) > 0.0)) break;
      const glm::dvec3 step = glm::inverse(J) * F;
      if (!std::isfinite(step.x + step.y + step.z)) break;
      u -= step.x;
      v -= step.y;
      t -= step.z;
    }
    if (!(u >= -kEdge && u <= 1.0 + kEdge && v >= -kEdge && v <= 1.0 + kEdge)) continue;
    if (!(t >= tMin && t <= tMax)) continue;
    cand[nCand++] = {t, u, v};
  }
  if (nCand == 2 && cand[1].t < cand[0].t) std::swap(cand[0], cand[1]);
  int n = 0;
  for (int i = 0; i < nCand; ++i) {
    if (n > 0 && roots[n - 1].t == cand[i].t) continue;
    const double u = cand[i].u, v = cand[i].v;
    SurfaceRoot& r = roots[n++];
    r.t = cand[i].t;
    r.u = u;
    r.v = v;
    r.normal = glm::cross(eu + v * euv, ev + u * euv);
  }
  return n;
}

void surfaceBoundsModel(const Surface& s, glm::dvec3* lo, glm::dvec3* hi) {
  glm::dvec3 ext(0.0);
  switch (s.type) {
    case Surface::Type::Sphere: ext = glm::dvec3(s.radius); break;
    case Surface::Type::Cylinder:
      for (int i = 0; i < 3; ++i)
        ext[i] = 0.5 * s.height * std::abs(s.axis[i]) +
                 s.radius * std::sqrt(std::max(0.0, 1.0 - s.axis[i] * s.axis[i]));
      break;
    case Surface::Type::Torus:
      for (int i = 0; i < 3; ++i)
        ext[i] = s.majorRadius * std::sqrt(std::max(0.0, 1.0 - s.axis[i] * s.axis[i])) + s.minorRadius;
      break;
    default: break;
  }
  *lo = s.center - ext;
  *hi = s.center + ext;
}

}  // namespace shadelab::tracer
