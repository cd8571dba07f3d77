// The prepared lighting model (src/core/shading/prepared_lighting.h) over a batch of hits that
// share one material, in double: structure-of-arrays loops the compiler vectorises, compiled
// for AVX-512, AVX2 and baseline x86-64 and picked at run time (GCC target_clones).
//
// Exactness: every lane performs the operations of gl::evaluatePrepared, clampColor and fog
// (§3.10) in the same order, with no fused multiply-adds (-ffp-contract=off) and IEEE sqrt
// and division, so a batch result is bit-identical to the scalar evaluation of the same hit,
// whatever the vector width, the batch size or the hit's position in the batch
// (tests/tracer/prepared_lighting_test.cpp). Conditionals become selects: a lane computes
// both sides and keeps the one the scalar code takes.
//
// What this does not do: shadows, area lights, colour material or lighting off (the caller
// uses the scalar path for those), float precision.
#pragma once

#include <cstddef>

#include "src/core/shading/lighting_model.h"
#include "src/core/shading/prepared_lighting.h"

namespace shadelab::tracer {

// Hits per kernel call; longer batches are cut into calls of this size.
inline constexpr std::size_t kShadeBatchLanes = 64;

struct ShadeBatchInput {
  const double* pEye[3];        // eye-space points, x, y, z arrays
  const double* normalUsed[3];  // after two-sided negation
};

// color[c][i] = the clamped, fogged colour of hit i (i < count), as shadePrepared gives it.
void shadeBatch(const gl::PreparedLighting<double>& lighting, const gl::PreparedMaterial<double>& material,
                const gl::FogParams<double>& fog, std::size_t count, const ShadeBatchInput& in,
                double* color[3]);

}  // namespace shadelab::tracer
