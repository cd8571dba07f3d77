// The diagnosis: when an image is not conformant, which known wrong or alternative behaviour
// explains it. Each catalogue entry is a real render of the scene with one behaviour changed
// (a scene-state toggle, a rasterizer variant switch, a transformed mesh, or an operation on
// the correct image), never a guess from statistics. An entry explains a violating pixel when
// the image and the entry's render agree there within one 8-bit step on every channel; the
// entries are ranked by the fraction of violating pixels each explains.
//
// The entries (id: what the renderer did):
//   screen-space-interpolation  affine (window-space) instead of perspective-correct
//   other-triangulation         the other diagonal of each quad, the fan from vertex 1 of each polygon
//   flat-vs-smooth              flat instead of smooth shading, or smooth instead of flat
//   provoking-vertex            the first instead of the last provoking vertex (or the reverse)
//   normalize                   normals renormalised or not, against the scene's `normalize`
//   viewer                      an infinite viewer instead of a local one, or the reverse
//   two-sided                   two-sided lighting toggled
//   specular-model              Phong's reflection vector instead of Blinn's half vector (or the reverse)
//   per-fragment-lighting       per-fragment instead of per-vertex lighting (or the reverse)
//   fog-factor                  the fog factor interpolated instead of the fog coordinate
//   fog-distance                radial instead of eye-plane fog distance (or the reverse)
//   flipped-rows                the image upside down (glReadPixels' bottom-first rows)
//   srgb-encoded                the output sRGB-encoded
//   edge-ownership              the other fill rule on shared edges (conformant by §3.5.1)
// An entry that cannot differ on this scene (no fog, no specular term, one method) is not
// rendered; one whose render equals the correct image everywhere is reported as not
// distinguishable. Entries that need the scene file reloaded with its state changed
// (provoking-vertex, normalize) are skipped when no loader is given.
//
// What this does not do: combinations of two mistakes, or behaviours outside this list.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "src/analysis/verify/envelope.h"
#include "src/analysis/verify/verdict.h"
#include "src/core/image/image.h"

namespace shadelab::verify {

// Loads the scene again with its state adjusted (gltf_loader.h LoadOptions::adjustState).
using SceneReloader = std::function<Scene(const std::function<void(SceneState&)>& adjust)>;

struct CatalogueEntry {
  std::string id;
  std::string description;  // what the renderer did, for this scene and method
};

enum class EntryStatus { Ranked, NotApplicable, Indistinguishable };

struct Explanation {
  CatalogueEntry entry;
  EntryStatus status = EntryStatus::Ranked;
  std::string note;     // why not applicable
  long explained = 0;   // violating pixels the entry's render matches
  double fraction = 0;  // explained / violating
  long differing = 0;   // pixels where the entry's render differs from the correct one
};

struct Diagnosis {
  std::vector<Explanation> ranked;  // Ranked entries, best first, then the others
  long violating = 0;
  int renders = 0;  // the catalogue's renders
  double seconds = 0;
};

// The ids above, in that order.
std::vector<std::string> catalogueIds();

// Renders every applicable entry and ranks it against `image`'s violations (verdict.violating
// must be > 0). `correct` is the scene as drawn (Envelope::asDrawn), what the entries vary
// and are compared with. `reload` may be empty.
Diagnosis diagnose(const Scene& scene, const SceneReloader& reload, const EnvelopeOptions& options,
                   const Image& image, const Verdict& verdict, const Image& correct);

// "87.3% of the violating pixels match 'screen-space interpolation' (...)", one line per
// ranked entry, at most `top`.
std::string describe(const Diagnosis& diagnosis, int top = 5);

}  // namespace shadelab::verify
