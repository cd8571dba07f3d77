// The loader's cost against its peer, tinygltf alone, on the same file in the same run: a
// 998,000-triangle sphere (`shadelab scene sphere --segments 1000 --rings 500` with a
// directional and a point light), written once to a temporary folder as a .glb, as a .gltf
// with its buffer in a base64 data URI, and as a .gltf with an external .bin.
//
// BM_Load/<form> loads the file once in a fresh process (this binary, run again with --child),
// as a command does, alternating loadScene (everything `shadelab inspect` does before printing:
// the checks, the decoding, eye space, the lint) with tinygltf's own LoadBinaryFromFile /
// LoadASCIIFromFile (images not decoded), each timed inside its process (start-up excluded).
// Counters: loader_s and tinygltf_s (medians), ratio (the median of the per-pair ratios
// loader / tinygltf); and the load's peak memory: how far it raised the process's peak resident
// set (VmHWM, reset just before the load through /proc/self/clear_refs), peak_over_buffer that
// growth over the decoded buffer bytes, transient_over_buffer the same without the bytes the
// returned Scene keeps (its arrays, in doubles), tinygltf_peak_over_buffer the peer's growth.
//
// BM_LoadWarm/<form> is the same pair in this process, again and again: the allocator's pages
// are mapped already then, which a command's single load never has (on a virtual machine a
// first touch of a page can cost more than the work done on it).
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "src/analysis/generate/gltf_writer.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/scene/gltf_loader.h"

namespace {

using namespace shadelab;
namespace fs = std::filesystem;

enum Form { kGlb = 0, kDataUri = 1, kExternalBin = 2 };
const char* const kFormNames[] = {"glb", "gltf_data_uri", "gltf_external_bin"};

struct BenchFiles {
  fs::path dir;
  std::string path[3];
  std::size_t bufferBytes = 0;
};

void writeBytes(const fs::path& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), std::streamsize(size));
  if (!out) {
    std::fprintf(stderr, "loader_bench: cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

// The scene of `shadelab scene sphere --segments 1000 --rings 500 --light directional:-1,-1,-1
// --light point:3,3,3`, in each form.
void writeFiles(BenchFiles& f) {
  generate::SphereOptions sphere;
  sphere.segments = 1000;
  sphere.rings = 500;
  generate::CommonOptions common;
  generate::LightSpec sun;
  sun.type = LightType::Directional;
  sun.direction = {-1.0, -1.0, -1.0};
  generate::LightSpec bulb;
  bulb.type = LightType::Point;
  bulb.position = {3.0, 3.0, 3.0};
  common.lights.lights = {sun, bulb};
  const nlohmann::json gltf = generate::makeSphereScene(sphere, common);
  const std::string text = gltf.dump(1) + "\n";
  writeBytes(f.path[kDataUri], text.data(), text.size());
  generate::GltfParts parts = generate::splitEmbeddedBuffer(gltf);
  f.bufferBytes = parts.buffer.size();
  const std::vector<std::uint8_t> glb = generate::encodeGlb(parts.json, parts.buffer);
  writeBytes(f.path[kGlb], glb.data(), glb.size());
  writeBytes(f.dir / "sphere.bin", parts.buffer.data(), parts.buffer.size());
  parts.json["buffers"][0]["uri"] = "sphere.bin";
  const std::string external = parts.json.dump(1) + "\n";
  writeBytes(f.path[kExternalBin], external.data(), external.size());
}

BenchFiles& files() {
  static BenchFiles f = [] {
    BenchFiles b;
    std::string pattern = (fs::temp_directory_path() / "shadelab-loader-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      std::perror("loader_bench: mkdtemp");
      std::exit(1);
    }
    b.dir = pattern;
    b.path[kGlb] = (b.dir / "sphere.glb").string();
    b.path[kDataUri] = (b.dir / "sphere.gltf").string();
    b.path[kExternalBin] = (b.dir / "sphere_bin.gltf").string();
    writeFiles(b);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(files().dir, ec);
    });
    return b;
  }();
  return f;
}

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
  return true;
}

// tinygltf alone: the peer. Returns whether it loaded.
bool tinygltfLoad(const std::string& path, Form form) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = form == kGlb ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                               : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  benchmark::DoNotOptimize(model.buffers.data());
  return ok;
}

std::size_t loaderLoad(const std::string& path) {
  const Scene scene = loadScene(path);
  return scene.triangleCount();
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// In-process, the same process loading again and again: the allocator's memory is warm then
// (pages already mapped), which a command's single load never sees.
void BM_LoadWarm(benchmark::State& state) {
  const Form form = Form(state.range(0));
  const std::string& path = files().path[form];
  std::vector<double> loader, peer, ratio;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!tinygltfLoad(path, form)) state.SkipWithError("tinygltf cannot load the file");
    const auto t1 = std::chrono::steady_clock::now();
    triangles = loaderLoad(path);
    const auto t2 = std::chrono::steady_clock::now();
    peer.push_back(seconds(t0, t1));
    loader.push_back(seconds(t1, t2));
    ratio.push_back(loader.back() / peer.back());
    state.SetIterationTime(loader.back());
  }
  state.SetLabel(kFormNames[form]);
  state.counters["triangles"] = double(triangles);
  state.counters["loader_s"] = median(loader);
  state.counters["tinygltf_s"] = median(peer);
  state.counters["ratio"] = median(ratio);
}
BENCHMARK(BM_LoadWarm)
    ->Arg(kGlb)
    ->Arg(kDataUri)
    ->Arg(kExternalBin)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(0.5);

// ---- peak resident set, in a fresh process ----

long statusKiB(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':')
      return std::atol(line.c_str() + n + 1);
  return -1;
}

// The bytes a Scene holds in its mesh arrays (what the caller keeps after the load).
std::size_t sceneBytes(const Scene& s) {
  std::size_t b = 0;
  for (const Mesh& m : s.meshes)
    b += m.positionsEye.capacity() * sizeof(glm::dvec3) + m.normalsEye.capacity() * sizeof(glm::dvec3) +
         m.facetNormalsEye.capacity() * sizeof(glm::dvec3) + m.colors.capacity() * sizeof(glm::dvec4) +
         m.triangles.capacity() * sizeof(Triangle) + m.polygonVertices.capacity() * sizeof(std::uint32_t) +
         m.polygons.capacity() * sizeof(Polygon);
  return b;
}

// The child: "--child loader|tinygltf FORM PATH": one load in a fresh process, as a command
// does it. Prints "<seconds> <peak growth KiB> <bytes the Scene keeps>".
int childLoad(const std::string& who, Form form, const std::string& path) {
  std::ofstream("/proc/self/clear_refs") << "5";  // resets VmHWM to the current VmRSS
  const long before = statusKiB("VmRSS");
  const auto t0 = std::chrono::steady_clock::now();
  if (who == "loader") {
    const Scene scene = loadScene(path);
    const double s = seconds(t0, std::chrono::steady_clock::now());
    std::printf("%.6f %ld %zu\n", s, statusKiB("VmHWM") - before, sceneBytes(scene));
    return 0;
  }
  if (!tinygltfLoad(path, form)) return 1;
  const double s = seconds(t0, std::chrono::steady_clock::now());
  std::printf("%.6f %ld 0\n", s, statusKiB("VmHWM") - before);
  return 0;
}

struct ChildResult {
  double seconds = 0, peakBytes = 0, keptBytes = 0;
};

bool runChild(const std::string& who, Form form, const std::string& path, ChildResult& r) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    const std::string formArg = std::to_string(int(form));
    execl("/proc/self/exe", "loader_bench", "--child", who.c_str(), formArg.c_str(), path.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, std::size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  long kib = 0;
  unsigned long long kept = 0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      std::sscanf(out.c_str(), "%lf %ld %llu", &r.seconds, &kib, &kept) != 3)
    return false;
  r.peakBytes = double(kib) * 1024.0;
  r.keptBytes = double(kept);
  return true;
}

// One load in a fresh process each, loader and tinygltf in turn (A B A B ...): the time of
// the load inside the process (its start-up excluded) and its peak memory.
void BM_Load(benchmark::State& state) {
  const Form form = Form(state.range(0));
  const std::string& path = files().path[form];
  std::vector<double> loader, peer, ratio, peak, peerPeak;
  double kept = 0;
  for (auto _ : state) {
    ChildResult a, b;
    if (!runChild("loader", form, path, a) || !runChild("tinygltf", form, path, b)) {
      state.SkipWithError("the child process failed");
      break;
    }
    loader.push_back(a.seconds);
    peer.push_back(b.seconds);
    ratio.push_back(a.seconds / b.seconds);
    peak.push_back(a.peakBytes);
    peerPeak.push_back(b.peakBytes);
    kept = a.keptBytes;
    state.SetIterationTime(a.seconds);
  }
  if (loader.empty()) return;
  const double buffer = double(files().bufferBytes);
  state.SetLabel(kFormNames[form]);
  state.counters["loader_s"] = median(loader);
  state.counters["tinygltf_s"] = median(peer);
  state.counters["ratio"] = median(ratio);
  state.counters["buffer_MB"] = buffer / 1e6;
  state.counters["peak_MB"] = median(peak) / 1e6;
  state.counters["scene_MB"] = kept / 1e6;
  state.counters["peak_over_buffer"] = median(peak) / buffer;
  state.counters["transient_over_buffer"] = (median(peak) - kept) / buffer;
  state.counters["tinygltf_peak_over_buffer"] = median(peerPeak) / buffer;
}
BENCHMARK(BM_Load)
    ->Arg(kGlb)
    ->Arg(kDataUri)
    ->Arg(kExternalBin)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::strcmp(argv[1], "--child") == 0)
    return childLoad(argv[2], Form(std::atoi(argv[3])), argv[4]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
