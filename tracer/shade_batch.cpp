#include "tracer/shade_batch.h"

#include <cmath>
#include <limits>

namespace shadelab::tracer {

namespace {

constexpr std::size_t kLanes = kShadeBatchLanes;

// x^s lane by lane, x >= 0: PreparedPower's evaluation with the exponent's bits outside the
// lane loop (the same multiplications in the same order as PreparedPower::operator()).
#define SHADELAB_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))

inline void powerLanes(const gl::PreparedPower<double>& p, std::size_t n, const double* __restrict x,
                       double* __restrict out) {
  if (p.general) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::pow(x[i], p.exponent);
    return;
  }
  if (p.integer == 0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = 1.0;
    return;
  }
  double base[kLanes];
  for (std::size_t i = 0; i < n; ++i) {
    base[i] = x[i];
    out[i] = 1.0;
  }
  for (unsigned k = unsigned(p.integer);;) {
    if (k & 1u)
      for (std::size_t i = 0; i < n; ++i) out[i] *= base[i];
    k >>= 1;
    if (k == 0) break;
    for (std::size_t i = 0; i < n; ++i) base[i] *= base[i];
  }
}

inline double clamp01Lane(double x) {
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

SHADELAB_CLONES
void shadeChunk(const gl::PreparedLighting<double>& lighting, const gl::PreparedMaterial<double>& m,
                const gl::FogParams<double>& fog, std::size_t n, const double* __restrict px,
                const double* __restrict py, const double* __restrict pz, const double* __restrict nx,
                const double* __restrict ny, const double* __restrict nz, double* __restrict outR,
                double* __restrict outG, double* __restrict outB) {
  constexpr double kMin = std::numeric_limits<double>::min();
  double cr[kLanes], cg[kLanes], cb[kLanes];
  double vx[kLanes], vy[kLanes], vz[kLanes];
  for (std::size_t i = 0; i < n; ++i) {
    cr[i] = m.base.x;
    cg[i] = m.base.y;
    cb[i] = m.base.z;
  }
  if (lighting.localViewer) {
    for (std::size_t i = 0; i < n; ++i) {
      const double x = -px[i], y = -py[i], z = -pz[i];
      const double len2 = (x * x + y * y) + z * z;
      const double inv = 1.0 / std::sqrt(len2);
      const bool ok = len2 > kMin;
      vx[i] = ok ? x * inv : 0.0;
      vy[i] = ok ? y * inv : 0.0;
      vz[i] = ok ? z * inv : 0.0;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      vx[i] = 0.0;
      vy[i] = 0.0;
      vz[i] = 1.0;
    }
  }
  double lx[kLanes], ly[kLanes], lz[kLanes], scale[kLanes], base[kLanes], factor[kLanes];
  for (std::size_t li = 0; li < lighting.lights.size(); ++li) {
    const gl::PreparedLight<double>& light = lighting.lights[li];
    const gl::PreparedMaterial<double>::PerLight& ml = m.lights[li];
    const bool scaled = light.attenuated || light.spot;
    if (light.positional) {
      const double qx = light.position.x, qy = light.position.y, qz = light.position.z;
      const double k0 = light.k0, k1 = light.k1, k2 = light.k2;
      const bool attenuated = light.attenuated;
      for (std::size_t i = 0; i < n; ++i) {
        const double tx = qx - px[i], ty = qy - py[i], tz = qz - pz[i];
        const double len2 = (tx * tx + ty * ty) + tz * tz;
        const double distance = std::sqrt(len2);
        const double inv = 1.0 / distance;
        const bool ok = len2 > kMin;
        lx[i] = ok ? tx * inv : 0.0;
        ly[i] = ok ? ty * inv : 0.0;
        lz[i] = ok ? tz * inv : 0.0;
        double denominator = k0 + k1 * distance + k2 * (distance * distance);
        denominator = denominator >= kMin ? denominator : kMin;
        scale[i] = attenuated ? 1.0 / denominator : 1.0;
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        lx[i] = light.directionToLight.x;
        ly[i] = light.directionToLight.y;
        lz[i] = light.directionToLight.z;
        scale[i] = 1.0;
      }
    }
    if (light.spot) {
      const double sx = light.spotDirection.x, sy = light.spotDirection.y, sz = light.spotDirection.z;
      for (std::size_t i = 0; i < n; ++i) {
        const double cosAngle = -((lx[i] * sx + ly[i] * sy) + lz[i] * sz);
        base[i] = cosAngle > 0.0 ? cosAngle : 0.0;
      }
      powerLanes(light.spotPower, n, base, factor);
      const double cutoff = light.spotCosCutoff;
      for (std::size_t i = 0; i < n; ++i) {
        const double cosAngle = -((lx[i] * sx + ly[i] * sy) + lz[i] * sz);
        // att * spot, as evaluatePrepared multiplies them.
        scale[i] = scale[i] * (cosAngle >= cutoff ? factor[i] : 0.0);
      }
    }
    // nDotL into base (clamped later per use).
    double nDotL[kLanes];
    for (std::size_t i = 0; i < n; ++i) nDotL[i] = (nx[i] * lx[i] + ny[i] * ly[i]) + nz[i] * lz[i];
    double sr[kLanes], sg[kLanes], sb[kLanes];
    if (ml.specularTerm) {
      if (lighting.phong) {
        for (std::size_t i = 0; i < n; ++i) {
          const double twoNDotL = 2.0 * nDotL[i];
          const double rx = twoNDotL * nx[i] - lx[i], ry = twoNDotL * ny[i] - ly[i],
                       rz = twoNDotL * nz[i] - lz[i];
          const double b = (rx * vx[i] + ry * vy[i]) + rz * vz[i];
          base[i] = b > 0.0 ? b : 0.0;
        }
      } else if (light.constantHalf) {
        const double hx = light.halfVector.x, hy = light.halfVector.y, hz = light.halfVector.z;
        for (std::size_t i = 0; i < n; ++i) {
          const double b = (nx[i] * hx + ny[i] * hy) + nz[i] * hz;
          base[i] = b > 0.0 ? b : 0.0;
        }
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          const double hx = lx[i] + vx[i], hy = ly[i] + vy[i], hz = lz[i] + vz[i];
          const double len2 = (hx * hx + hy * hy) + hz * hz;
          const double inv = 1.0 / std::sqrt(len2);
          const bool ok = len2 > kMin;
          const double ux = ok ? hx * inv : 0.0, uy = ok ? hy * inv : 0.0, uz = ok ? hz * inv : 0.0;
          const double b = (nx[i] * ux + ny[i] * uy) + nz[i] * uz;
          base[i] = b > 0.0 ? b : 0.0;
        }
      }
      powerLanes(m.shininess, n, base, factor);
      for (std::size_t i = 0; i < n; ++i) {
        const bool on = nDotL[i] > 0.0;
        sr[i] = on ? factor[i] * ml.specular.x : 0.0;
        sg[i] = on ? factor[i] * ml.specular.y : 0.0;
        sb[i] = on ? factor[i] * ml.specular.z : 0.0;
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) sr[i] = sg[i] = sb[i] = 0.0;
    }
    const double ar = ml.ambient.x, ag = ml.ambient.y, ab = ml.ambient.z;
    const double dr = ml.diffuse.x, dg = ml.diffuse.y, db = ml.diffuse.z;
    if (scaled) {
      for (std::size_t i = 0; i < n; ++i) {
        const double d = nDotL[i] > 0.0 ? nDotL[i] : 0.0;
        cr[i] = cr[i] + scale[i] * ((ar + d * dr) + sr[i]);
        cg[i] = cg[i] + scale[i] * ((ag + d * dg) + sg[i]);
        cb[i] = cb[i] + scale[i] * ((ab + d * db) + sb[i]);
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const double d = nDotL[i] > 0.0 ? nDotL[i] : 0.0;
        cr[i] = cr[i] + ((ar + d * dr) + sr[i]);
        cg[i] = cg[i] + ((ag + d * dg) + sg[i]);
        cb[i] = cb[i] + ((ab + d * db) + sb[i]);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    cr[i] = clamp01Lane(cr[i]);
    cg[i] = clamp01Lane(cg[i]);
    cb[i] = clamp01Lane(cb[i]);
  }
  if (fog.kind == gl::FogKind::None) {
    for (std::size_t i = 0; i < n; ++i) {
      outR[i] = cr[i];
      outG[i] = cg[i];
      outB[i] = cb[i];
    }
    return;
  }
  // The fog factor per lane (std::exp is scalar), then the mix.
  double f[kLanes];
  for (std::size_t i = 0; i < n; ++i) {
    const double c =
        fog.radial ? std::sqrt((px[i] * px[i] + py[i] * py[i]) + pz[i] * pz[i]) : std::abs(pz[i]);
    f[i] = gl::fogFactor(fog, c);
  }
  const double fr = fog.color.x, fg = fog.color.y, fb = fog.color.z;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = 1.0 - f[i];
    outR[i] = clamp01Lane(f[i] * cr[i] + g * fr);
    outG[i] = clamp01Lane(f[i] * cg[i] + g * fg);
    outB[i] = clamp01Lane(f[i] * cb[i] + g * fb);
  }
}

}  // namespace

void shadeBatch(const gl::PreparedLighting<double>& lighting, const gl::PreparedMaterial<double>& material,
                const gl::FogParams<double>& fog, std::size_t count, const ShadeBatchInput& in,
                double* color[3]) {
  for (std::size_t start = 0; start < count; start += kLanes) {
    const std::size_t n = std::min(kLanes, count - start);
    shadeChunk(lighting, material, fog, n, in.pEye[0] + start, in.pEye[1] + start, in.pEye[2] + start,
               in.normalUsed[0] + start, in.normalUsed[1] + start, in.normalUsed[2] + start, color[0] + start,
               color[1] + start, color[2] + start);
  }
}

}  // namespace shadelab::tracer
