// The registry of artefact kinds (registry.h): one entry per kind, each built from its
// options struct's fields, so a default is written once (in the kind's header) and --help
// shows that value.
#include "src/analysis/artefacts/registry.h"

#include <cstdio>
#include <utility>

#include "src/analysis/artefacts/artefact_runs.h"

namespace shadelab::artefacts {

namespace {

// "0.5,1,2": a default list as --help shows it.
std::string listText(const std::vector<double>& values) {
  std::string s;
  char buffer[32];
  for (double v : values) {
    std::snprintf(buffer, sizeof buffer, "%g", v);
    s += (s.empty() ? "" : ",") + std::string(buffer);
  }
  return s;
}
std::string listText(const std::vector<int>& values) {
  return listText(std::vector<double>(values.begin(), values.end()));
}

KindOption optionOf(std::string flag, std::string help, OptionType type, double defaultValue = 0) {
  KindOption o;
  o.flag = std::move(flag);
  o.help = std::move(help);
  o.type = type;
  o.defaultValue = defaultValue;
  return o;
}

// One option of the kind whose options struct is O: its description and how its value is set.
template <class O>
struct Field {
  KindOption option;
  std::function<void(O&, const OptionValue&)> set;
};

template <class O>
Field<O> integer(std::string flag, std::string help, int O::*field) {
  return {optionOf(std::move(flag), std::move(help), OptionType::Integer, double(O{}.*field)),
          [field](O& o, const OptionValue& v) { o.*field = std::get<int>(v); }};
}

template <class O>
Field<O> number(std::string flag, std::string help, double O::*field) {
  return {optionOf(std::move(flag), std::move(help), OptionType::Number, O{}.*field),
          [field](O& o, const OptionValue& v) { o.*field = std::get<double>(v); }};
}

template <class O>
Field<O> numberList(std::string flag, std::string help, std::vector<double> O::*field) {
  return {optionOf(std::move(flag), help + " (default " + listText(O{}.*field) + ")", OptionType::NumberList),
          [field](O& o, const OptionValue& v) { o.*field = std::get<std::vector<double>>(v); }};
}

template <class O>
Field<O> wholeNumberList(std::string flag, std::string help, std::vector<int> O::*field) {
  return {optionOf(std::move(flag), help + " (default " + listText(O{}.*field) + ")",
                   OptionType::WholeNumberList),
          [field](O& o, const OptionValue& v) { o.*field = std::get<std::vector<int>>(v); }};
}

template <class O>
Field<O> vec3(std::string flag, std::string help, glm::dvec3 O::*field) {
  const glm::dvec3 d = O{}.*field;
  const std::string text = listText(std::vector<double>{d.x, d.y, d.z});
  KindOption option = optionOf(std::move(flag), help + " (default " + text + ")", OptionType::Vec3);
  option.example = text;
  return {option, [field](O& o, const OptionValue& v) { o.*field = std::get<glm::dvec3>(v); }};
}

// A kind from its options struct O, its result R, its run and its exit rule (nothing: a run
// that finished measured what it is for).
template <class O, class R>
ArtefactKind kind(std::string name, std::vector<Field<O>> fields, R (*run)(const O&, const RunContext&),
                  std::string (*notMeasured)(const R&) = nullptr) {
  ArtefactKind k;
  k.name = std::move(name);
  for (const Field<O>& f : fields) k.options.push_back(f.option);
  k.prepare = [fields, run, notMeasured](const OptionValues& given,
                                         const RunContext& context) -> PreparedRun {
    O options;
    for (const Field<O>& f : fields)
      if (const auto it = given.find(f.option.flag); it != given.end()) f.set(options, it->second);
    validate(options, context);
    return [options, context, run, notMeasured] {
      const R r = run(options, context);
      return KindOutcome{r.toJson(), r.table(), notMeasured ? notMeasured(r) : std::string()};
    };
  };
  return k;
}

// tvertex measures a seam; too few samples along it in the image is no measurement.
std::string seamNotMeasured(const TVertexResult& r) {
  if (r.seamMeasurable) return "";
  return "the seam is not measurable: " + std::to_string(r.seamSamples) + " samples along it (need " +
         std::to_string(kMinSeamSamples) + "); a larger --size shows more of it";
}

std::vector<ArtefactKind> makeKinds() {
  using P = PerspectiveOptions;
  using S = SilhouetteOptions;
  using O = OrientationOptions;
  using T = TVertexRunOptions;
  using H = HighlightOptions;
  using M = MachbandOptions;
  using N = NormalsOptions;
  using F = FogOptions;
  using A = AttenuationOptions;
  // fog's range is two fields, set from one "start,end" option.
  const std::string fogRangeDefault = listText(std::vector<double>{F{}.start, F{}.end});
  KindOption fogRange = optionOf("--fog-range", "Linear fog start,end (default " + fogRangeDefault + ")",
                                 OptionType::NumberTuple);
  fogRange.count = 2;
  fogRange.example = fogRangeDefault;
  const Field<F> fogRangeField{fogRange, [](F& o, const OptionValue& v) {
                                 const auto& range = std::get<std::vector<double>>(v);
                                 o.start = range[0], o.end = range[1];
                               }};
  std::vector<ArtefactKind> kinds;
  kinds.push_back(kind<P, PerspectiveResult>(
      "perspective",
      {numberList<P>("--lengths", "Floor lengths, comma-separated", &P::lengths),
       number<P>("--camera-height", "Eye height over the floor's near edge", &P::cameraHeight),
       number<P>("--camera-back", "Eye distance behind the near edge", &P::cameraBack)},
      runPerspective));
  kinds.push_back(kind<S, SilhouetteResult>(
      "silhouette", {wholeNumberList<S>("--segments", "Sphere tessellations", &S::segments)}, runSilhouette));
  kinds.push_back(kind<O, OrientationResult>(
      "orientation",
      {integer<O>("--angles", "Number of rotations over [0, 180) degrees", &O::angles),
       numberList<O>("--values", "The quad's four vertex values", &O::values)},
      runOrientation));
  kinds.push_back(kind<T, TVertexResult>(
      "tvertex",
      {number<T>("--t-position", "Where the T vertex lies on the edge, (0, 1)", &T::tPosition),
       integer<T>("--subpixel-bits", "Rasterizer vertex snapping bits (0 to 16, as render)",
                  &T::subpixelBits),
       number<T>("--camera-roll", "Roll of the camera (degrees): the seam off the pixel rows",
                 &T::cameraRollDegrees)},
      runTVertex, seamNotMeasured));
  kinds.push_back(
      kind<H, HighlightResult>("highlight",
                               {wholeNumberList<H>("--segments", "Sphere tessellations", &H::segments),
                                numberList<H>("--shininess", "Specular exponents", &H::shininess)},
                               runHighlight));
  kinds.push_back(kind<M, MachbandResult>(
      "machband",
      {integer<M>("--sphere-segments", "Sphere tessellation", &M::segments),
       number<M>("--row-offset", "Profile row above the centre, in projected radii", &M::rowOffset),
       number<M>("--dog-sigma", "Difference-of-Gaussians sigma (pixels)", &M::dogSigma)},
      runMachband));
  kinds.push_back(kind<N, NormalsResult>("normals",
                                         {integer<N>("--quads", "Facets of the strip", &N::quads),
                                          number<N>("--depth", "Ridge height of the strip", &N::depth)},
                                         runNormals));
  kinds.push_back(kind<F, FogResult>(
      "fog", {numberList<F>("--yaw", "Camera yaw angles in degrees", &F::yawDegrees), fogRangeField},
      runFog));
  kinds.push_back(kind<A, AttenuationResult>(
      "attenuation",
      {wholeNumberList<A>("--cells", "Grid resolutions", &A::cells),
       vec3<A>("--attenuation", "k0,k1,k2", &A::attenuation),
       number<A>("--light-height", "Point light height over the plane", &A::lightHeight)},
      runAttenuation));
  return kinds;
}

}  // namespace

const std::vector<ArtefactKind>& artefactKinds() {
  static const std::vector<ArtefactKind> kinds = makeKinds();
  return kinds;
}

const ArtefactKind* findArtefactKind(const std::string& name) {
  for (const ArtefactKind& k : artefactKinds())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace shadelab::artefacts
