#include "tracer/area_light.h"

#include "src/core/shading/shading_context.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shadelab::tracer {

namespace {

// Area-weighted terms of one cell: ambient, diffuse, specular (each RGB).
using Terms = std::array<double, 9>;

Terms add(const Terms& a, const Terms& b) {
  Terms r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + b[i];
  return r;
}

double colourError(const Terms& fine, const Terms& coarse) {
  double e = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double f = fine[c] + fine[3 + c] + fine[6 + c];
    const double q = coarse[c] + coarse[3 + c] + coarse[6 + c];
    e = std::max(e, std::abs(f - q));
  }
  return e;
}

// 3-point Gauss-Legendre on [0, 1].
constexpr double kNode[3] = {0.5 - 0.3872983346207416885, 0.5, 0.5 + 0.3872983346207416885};
constexpr double kWeight[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

struct Cell {
  double s0, t0, size;
  Terms coarse;                   // Q1 on the cell
  std::array<Terms, 4> quarters;  // Q1 on each quarter: their sum is Q2
  double error;
};

bool lessError(const Cell& a, const Cell& b) {
  return a.error < b.error;
}

}  // namespace

struct AreaScratch {
  std::vector<Cell> heap;
};
void AreaScratchDeleter::operator()(AreaScratch* s) const {
  delete s;
}
AreaScratch* newAreaScratch() {
  return new AreaScratch;
}

template <typename T>
AreaLightSetup<T> makeAreaLightSetup(const AreaLight& light) {
  AreaLightSetup<T> s;
  s.light = &light;
  Light point = light.pointLight;
  point.positionEye = glm::dvec4(light.centerEye, 1.0);
  point.spotDirectionEye = light.normalEye;
  s.base = makeLightParams<T>(point);
  s.base.positional = true;
  return s;
}

template <typename T>
AreaIntegral integrateAreaLight(const AreaLightSetup<T>& setup, const gl::MaterialParams<T>& m,
                                const gl::LightingParams<T>& params, const Vec3<T>& pEye, const Vec3<T>& nEye,
                                const Vec3<T>& vEye, double tolerance, std::int64_t maxEvaluations,
                                const Visibility& visibility, AreaScratch& scratch) {
  const AreaLight& area = *setup.light;
  AreaIntegral result;
  gl::LightParams<T> point = setup.base;
  gl::LightParams<T> shadowed = setup.base;
  shadowed.diffuse = Vec3<T>(T(0));
  shadowed.specular = Vec3<T>(T(0));

  auto integrand = [&](double s, double t, double weight, Terms& acc) {
    const glm::dvec3 pLight = area.pointEye(s, t);
    const bool lit = !visibility.visible || visibility.visible(visibility.context, pLight);
    gl::LightParams<T>& l = lit ? point : shadowed;
    l.positionEye = Vec4<T>(Vec3<T>(pLight), T(1));
    const gl::LightTerms<T> terms = gl::evaluateLight<gl::kAllFeatures>(l, m, params, pEye, nEye, vEye);
    const double w = weight * double(terms.attenuation * terms.spot);
    for (int c = 0; c < 3; ++c) {
      acc[c] += w * double(terms.ambient[c]);
      acc[3 + c] += w * double(terms.diffuse[c]);
      acc[6 + c] += w * double(terms.specular[c]);
    }
    ++result.evaluations;
  };
  auto gauss = [&](double s0, double t0, double size) {
    Terms acc{};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        integrand(s0 + size * kNode[i], t0 + size * kNode[j], size * size * kWeight[i] * kWeight[j], acc);
    return acc;
  };
  auto makeCell = [&](double s0, double t0, double size, const Terms& coarse) {
    Cell c{s0, t0, size, coarse, {}, 0.0};
    const double h = 0.5 * size;
    c.quarters[0] = gauss(s0, t0, h);
    c.quarters[1] = gauss(s0 + h, t0, h);
    c.quarters[2] = gauss(s0, t0 + h, h);
    c.quarters[3] = gauss(s0 + h, t0 + h, h);
    const Terms fine = add(add(c.quarters[0], c.quarters[1]), add(c.quarters[2], c.quarters[3]));
    c.error = colourError(fine, coarse);
    return c;
  };

  std::vector<Cell>& heap = scratch.heap;
  heap.clear();
  heap.push_back(makeCell(0.0, 0.0, 1.0, gauss(0.0, 0.0, 1.0)));
  double totalError = heap.front().error;
  while (totalError > tolerance) {
    if (result.evaluations + 144 > maxEvaluations) {
      result.converged = false;
      break;
    }
    std::pop_heap(heap.begin(), heap.end(), lessError);
    const Cell parent = heap.back();
    heap.pop_back();
    totalError -= parent.error;
    const double h = 0.5 * parent.size;
    const double s[4] = {parent.s0, parent.s0 + h, parent.s0, parent.s0 + h};
    const double t[4] = {parent.t0, parent.t0, parent.t0 + h, parent.t0 + h};
    for (int q = 0; q < 4; ++q) {
      heap.push_back(makeCell(s[q], t[q], h, parent.quarters[q]));
      totalError += heap.back().error;
      std::push_heap(heap.begin(), heap.end(), lessError);
    }
    // The running sum drifts by rounding; recompute it when it claims convergence.
    if (totalError <= tolerance) {
      totalError = 0.0;
      for (const Cell& c : heap) totalError += c.error;
    }
  }
  // The estimate is the sum of every leaf's finer rule, Q2.
  Terms sum{};
  // Summing in heap order is deterministic: the heap's layout depends only on the inputs.
  for (const Cell& c : heap)
    for (const Terms& q : c.quarters) sum = add(sum, q);
  result.ambient = glm::dvec3(sum[0], sum[1], sum[2]);
  result.diffuse = glm::dvec3(sum[3], sum[4], sum[5]);
  result.specular = glm::dvec3(sum[6], sum[7], sum[8]);
  result.errorEstimate = totalError;
  return result;
}

template AreaLightSetup<double> makeAreaLightSetup<double>(const AreaLight&);
template AreaLightSetup<float> makeAreaLightSetup<float>(const AreaLight&);
template AreaIntegral integrateAreaLight<double>(const AreaLightSetup<double>&,
                                                 const gl::MaterialParams<double>&,
                                                 const gl::LightingParams<double>&, const Vec3<double>&,
                                                 const Vec3<double>&, const Vec3<double>&, double,
                                                 std::int64_t, const Visibility&, AreaScratch&);
template AreaIntegral integrateAreaLight<float>(const AreaLightSetup<float>&,
                                                const gl::MaterialParams<float>&,
                                                const gl::LightingParams<float>&, const Vec3<float>&,
                                                const Vec3<float>&, const Vec3<float>&, double, std::int64_t,
                                                const Visibility&, AreaScratch&);

}  // namespace shadelab::tracer
