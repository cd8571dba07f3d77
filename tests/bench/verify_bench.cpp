// verify's cost against its peer, one rasterizer render of the same scene, in the same run: a
// ~100k-triangle sphere at 1024x1024, Gouraud. BM_Render is the peer; BM_Verdict builds the
// envelope and judges a correct image (the goal: at most 2x the peer), and BM_Envelope and
// BM_Judge are its two parts; BM_Diagnosis renders the catalogue for an image with a mistake
// (flat shading where Gouraud is claimed: on this finely tessellated sphere affine
// interpolation stays inside the envelope); its counter seconds_per_render is the cost of one
// catalogue entry (the goal: at most half a render each), BM_RenderExaminedRows the render
// part of one.
#include <malloc.h>

#include <benchmark/benchmark.h>

#include "src/analysis/verify/verify.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace shadelab;

const Scene& benchScene() {
  static const Scene scene = [] {
    Scene s = raster::testing::emptyScene();
    Light l;
    l.positionEye = {3, 3, 0, 1};
    s.lights.push_back(l);
    Material m;
    m.front.specular = {0.6, 0.6, 0.6, 1};
    m.front.shininess = 30;
    s.materials.push_back(m);
    s.meshes.push_back(
        test::sphereMesh({.center = {0, 0, -4}, .radius = 1.5, .stacks = 158, .slices = 316}, 0));
    return s;
  }();
  return scene;
}

constexpr int kSide = 1024;

render::Request request(render::Interpolation rule = render::Interpolation::Perspective) {
  render::Request r;
  r.method = render::Method::Gouraud;
  r.viewport = {kSide, kSide};
  r.progress = false;
  r.raster.interpolation = rule;
  return r;
}

verify::VerifyOptions options() {
  verify::VerifyOptions o;
  o.envelope.method = render::Method::Gouraud;
  o.envelope.viewport = {kSide, kSide};
  return o;
}

void BM_Render(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(render::render(benchScene(), request()).color.data().data());
  state.counters["triangles"] = double(benchScene().triangleCount());
}

void BM_Verdict(benchmark::State& state) {
  const Image image = render::render(benchScene(), request()).color;
  verify::VerifyOptions o = options();
  o.diagnose = false;
  long violating = 0;
  for (auto _ : state) violating = verify::verifyImage(benchScene(), {}, o, image).verdict.violating;
  state.counters["violating"] = double(violating);
}

// The verdict's two parts: the envelope (image-independent) and the judging pass.
void BM_Envelope(benchmark::State& state) {
  const verify::VerifyOptions o = options();
  long ranges = 0;
  for (auto _ : state) ranges = verify::buildEnvelope(benchScene(), o.envelope).ranges.candidates;
  state.counters["candidates"] = double(ranges);
}

void BM_Judge(benchmark::State& state) {
  const Image image = render::render(benchScene(), request()).color;
  const verify::Envelope envelope = verify::buildEnvelope(benchScene(), options().envelope);
  long violating = 0;
  for (auto _ : state) violating = verify::judge(envelope, image).violating;
  state.counters["violating"] = double(violating);
}

void BM_Diagnosis(benchmark::State& state) {
  render::Request flat = request();
  flat.method = render::Method::Flat;
  const Image image = render::render(benchScene(), flat).color;
  const verify::VerifyOptions o = options();
  const verify::Envelope envelope = verify::buildEnvelope(benchScene(), o.envelope);
  const verify::Verdict verdict = verify::judge(envelope, image);
  const Image correct = verify::renderAsDrawn(benchScene(), o.envelope);
  // Every violating pixel counts: the catalogue is rendered whatever their number.
  verify::DiagnosisRule rule;
  rule.minSupport = 1;
  int renders = 0;
  double seconds = 0;
  for (auto _ : state) {
    const verify::Diagnosis d = verify::diagnose(benchScene(), {}, o.envelope, image, verdict, correct, rule);
    renders = d.renders;
    seconds = d.seconds;
  }
  state.counters["violating"] = double(verdict.violating);
  state.counters["renders"] = renders;
  state.counters["seconds_per_render"] = seconds / renders;
}

// One render of the rows a diagnosis examines on a wholly wrong image: 48 of the 128 bands of 8
// rows, evenly spaced (catalogue.h's choice), the way each catalogue entry is drawn.
void BM_RenderExaminedRows(benchmark::State& state) {
  render::Request r = request();
  r.raster.evaluation = render::Evaluation::Direct;
  r.onlyRows.assign(kSide, 0);
  constexpr int kBands = kSide / 8, kExamined = 48;
  for (int k = 0; k < kExamined; ++k)
    for (int row = 0; row < 8; ++row) r.onlyRows[std::size_t(k * kBands / kExamined * 8 + row)] = 1;
  for (auto _ : state) benchmark::DoNotOptimize(render::render(benchScene(), r).color.data().data());
}
BENCHMARK(BM_RenderExaminedRows)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderVariant(benchmark::State& state) {
  render::Request r = request();
  if (state.range(0)) r.raster.evaluation = render::Evaluation::Direct;
  if (state.range(1)) r.aovs.primid = r.aovs.coverage = true;
  for (auto _ : state) benchmark::DoNotOptimize(render::render(benchScene(), r).color.data().data());
}
BENCHMARK(BM_RenderVariant)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Verdict)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Envelope)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Judge)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Diagnosis)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

// The shadelab executable's malloc policy (src/cli/shadelab.cpp): freed blocks up to 32 MiB are
// reused rather than returned, so a verdict's or an entry's buffers cost what they cost in the
// command, not a fresh set of page faults per iteration.
int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
