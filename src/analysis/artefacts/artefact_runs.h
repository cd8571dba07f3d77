// Every artefact kind's options, result and run, for the callers that use several (the
// report's artefacts page, the tests): one include of the nine kinds' headers. A caller that
// needs one kind includes its header; one that goes through the list of kinds (the CLI)
// includes registry.h.
//
// The runs behind `shadelab artefacts KIND`: each kind generates its scene with the generator
// library (src/analysis/generate/scenes.h), writes it into the output folder and loads it back
// with the glTF loader (the path a user's files take), renders the ground truth (tracer) and the
// rasterized variants, measures with measures.h, and writes its images there. Each returns a
// result struct (the numbers, for tests) and its JSON (what DIR/KIND.json holds). The steps
// they share are in run_support.h, internal to this folder.
//
// What this does not do: declare anything itself.
#pragma once

#include "src/analysis/artefacts/attenuation.h"
#include "src/analysis/artefacts/fog.h"
#include "src/analysis/artefacts/highlight.h"
#include "src/analysis/artefacts/machband.h"
#include "src/analysis/artefacts/normals.h"
#include "src/analysis/artefacts/orientation.h"
#include "src/analysis/artefacts/perspective.h"
#include "src/analysis/artefacts/run_context.h"
#include "src/analysis/artefacts/silhouette.h"
#include "src/analysis/artefacts/tvertex.h"
