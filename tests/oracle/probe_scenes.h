// Random probe scenes: kCells x kCells large triangles, one per cell of a square image, each
// with its own random material, normal, vertex colour, depth and facing, under one random
// light and state configuration (ProbeConfig). Flat-shaded, each triangle is one colour, its
// provoking vertex's, read at Probe's pixel: mesa_model_test.cpp compares those with the
// shared model; oracle_test.cpp also draws the same scenes with the rasterizer.
//
// The triangles lie in planes of constant eye z, so the fog coordinate is the vertex's too.
// Parameters stay inside GL's ranges, and shininess is never exactly 0 unless a config asks
// (Mesa and the model part there: oracle_mesa_bugs.*).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "src/core/scene/scene.h"

namespace shadelab::oracle {

constexpr int kCells = 8;
constexpr int kCellPixels = 32;
constexpr int kSize = kCells * kCellPixels;  // the probe image is kSize x kSize
constexpr int kLegPixels = 24;

// Deterministic uniform numbers from a fixed-seed engine (no std distributions, whose output
// differs between standard libraries).
class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}
  double uniform(double lo = 0.0, double hi = 1.0) {
    const double u = double(engine_() >> 8) * (1.0 / 16777216.0);
    return lo + (hi - lo) * u;
  }
  bool chance(double p) { return uniform() < p; }
  glm::dvec3 color(double lo = 0.0, double hi = 1.0) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
  }
  glm::dvec3 unit() {
    for (;;) {
      const glm::dvec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
      const double l = glm::length(v);
      if (l > 0.1 && l <= 1.0) return v / l;
    }
  }

 private:
  std::mt19937 engine_;
};

struct ProbeConfig {
  int directional = 0, point = 0, spot = 0;
  bool attenuation = false;
  bool localViewer = false;
  bool twoSide = false;
  bool backFacing = false;  // some probes face away (double-sided materials)
  bool vertexColors = false;
  bool colorMaterial = false;  // random mode and face per scene
  bool gltfRule = false;       // Mesh::vertexColorDrivesMaterial
  bool lighting = true;
  bool unnormalized = false;  // normalize off, normals of random length
  bool emission = false;
  FogMode fog = FogMode::None;
  // Shininess 0 is where Mesa and the model part (oracle_mesa_bugs.*): the general tests keep every
  // shininess in [0.5, 128]; these force it.
  bool shininessZero = false;       // both faces of every material
  bool frontShininessZero = false;  // front 0, back in [0.5, 128]
  int colorMaterialFace = -1;       // -1: random; else a Face
  bool workAroundMesaBugs = true;
};

struct Probe {
  std::size_t mesh;
  int pixelX, glRow;  // the pixel read, GL row counted from the bottom
  bool frontFacing;
};

// A random scene of kCells^2 probe triangles for `cfg`; one Probe per triangle (= per mesh).
Scene probeScene(Random& r, const ProbeConfig& cfg, std::vector<Probe>* probes);

}  // namespace shadelab::oracle
