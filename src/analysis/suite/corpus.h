// The conformance corpus of `shadelab suite generate` (docs/SUITE.md, "The corpus"): a few
// hundred small scenes over the OpenGL 2.1 fixed-function state space, each named by what it
// sets (deqp's dotted names), with its image size and shade model, written as a caselist
// (src/core/scene/caselist.h) and one self-contained .gltf per case.
//
// The corpus has a core and groups. The core is a pairwise covering design (pairwise.h) over
// the axes coreAxes() lists: every two values of every two axes meet in some case. The groups
// each take a few axes in full (spot exponent x cutoff, light x attenuation x viewer, fog mode x
// distance x projection, facing x light, colour material mode x face, primitive x provoking
// vertex, scale x normalize) and the extremes are one case each (grazing light, shininess 0 and 128, tiny and
// sliver triangles, far from the origin, a near plane close to the eye, 8 lights, area-light
// emulation, a light inside the surface). Every scene is built by the generator
// (src/analysis/generate/scenes.h) and stays within what GL 2.1 fixed function can draw: at
// most 8 lights counting area-light emulation, shininess and spot exponent in [0, 128], spot
// cutoff in [0, 90] or 180, the Blinn specular term, no depth-cue fog.
//
// The version (CorpusOptions::version) is written into the caselist's version line and every
// scene's asset.extras.shadelab_corpus_version; the same version gives byte-identical files.
// Change kCorpusVersion whenever a case's scene, size, method or name changes, so a baseline
// recorded against one corpus is never compared with another.
//
// What it does not do: render or judge the cases (the runner does, docs/SUITE.md), or read a
// corpus back (caselist.h reads the list).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/analysis/suite/pairwise.h"
#include "src/core/scene/caselist.h"

namespace shadelab::suite {

inline constexpr const char* kCorpusVersion = "1";

struct CorpusOptions {
  std::string version = kCorpusVersion;  // letters, digits, '.', '_', '-'
};

struct CorpusCase {
  std::string name;
  std::string group;  // the name's first component: "core", "spot", ..., "extreme"
  int width = 64, height = 64;
  std::string method;   // "flat" | "gouraud"
  nlohmann::json gltf;  // the scene, its buffer embedded, asset.extras carrying the version
  DesignRow core;       // core cases: the value of each of coreAxes(); empty for the others
};

// One axis of the core design; `values` are the names' tokens for its values.
struct CorpusAxis {
  std::string name;
  std::vector<std::string> values;
};
const std::vector<CorpusAxis>& coreAxes();
// The core's rows: pairwiseDesign() over coreAxes()' sizes.
std::vector<DesignRow> coreDesign();

// Throws InputError (naming --corpus-version) for a version a caselist cannot carry.
void validateCorpusOptions(const CorpusOptions& options);

// Every case, core first, then the groups, in a fixed order.
std::vector<CorpusCase> generateCorpus(const CorpusOptions& options);

// Letters, digits, '.', '_', '-', not empty.
bool isValidCaseName(const std::string& name);

// A case's scene file relative to the corpus folder, "cases/NAME.gltf", and its bytes.
std::string caseScenePath(const CorpusCase& c);
std::string caseSceneText(const CorpusCase& c);
// The caselist's entries for the cases, in order.
std::vector<SuiteCase> caselistOf(const std::vector<CorpusCase>& cases);

// Whether `dir` may be written to: it does not exist, is empty, or holds a corpus (a
// caselist.txt with a corpus version line). Throws InputError naming `dir` otherwise.
void checkCorpusFolder(const std::string& dir);

// Generates the corpus and writes DIR/caselist.txt and DIR/cases/NAME.gltf, each file
// atomically (src/core/util/atomic_file.h); creates DIR and DIR/cases as needed, and removes
// the .gltf files of DIR/cases that the corpus no longer has. Checks the folder first
// (checkCorpusFolder). Returns the cases written.
std::vector<CorpusCase> writeCorpus(const std::string& dir, const CorpusOptions& options);

}  // namespace shadelab::suite
