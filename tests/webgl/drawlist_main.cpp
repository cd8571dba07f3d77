// shadelab-webgl-drawlist: writes the draw list (drawlist.h) of a scene at an image size, for
// the WebGL 2 page that draws it as fixed-function OpenGL 2.1 would (tests/webgl/README.md).
//
//   shadelab-webgl-drawlist SCENE --size WxH -o DRAWLIST.json
//   shadelab-webgl-drawlist --oracle NAME --size WxH -o DRAWLIST.json --write-scene FILE.gltf
//   shadelab-webgl-drawlist --list-oracle
//
// SCENE is loaded with the project's loader (LoadOptions::viewport = the size, as `render` and
// `verify` load it). An oracle scene (tests/oracle/oracle_scenes.h, built in code) is written
// as a scene file first (scene_file.h) and the draw list is made from that file read back,
// after checking that it still is the oracle scene, so the page draws exactly what
// `shadelab verify FILE.gltf` judges. Outputs are written atomically.
// Exit codes: 0 written, 2 bad input (the message says what and how to fix it).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"
#include "tests/webgl/drawlist.h"
#if SHADELAB_WEBGL_WITH_ORACLE
#include "tests/oracle/oracle_scenes.h"
#include "tests/webgl/scene_file.h"
#endif

namespace {

constexpr const char* kUsage =
    "usage: shadelab-webgl-drawlist SCENE --size WxH -o DRAWLIST.json\n"
    "       shadelab-webgl-drawlist --oracle NAME --size WxH -o DRAWLIST.json --write-scene FILE.gltf\n"
    "       shadelab-webgl-drawlist --list-oracle\n";

int fail(const std::string& why) {
  std::fprintf(stderr, "shadelab-webgl-drawlist: error: %s\n%s", why.c_str(), kUsage);
  return 2;
}

bool parseSize(const std::string& s, shadelab::Viewport* vp) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x') return false;
  if (w < 1 || h < 1 || w > 8192 || h > 8192) return false;
  *vp = {w, h};
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shadelab;
  std::string scenePath, oracleName, output, sceneOut;
  Viewport vp{0, 0};
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasNext = i + 1 < argc;
    if (a == "-h" || a == "--help") {
      std::printf("writes the WebGL draw list of a scene (tests/webgl/README.md)\n%s", kUsage);
      return 0;
    } else if (a == "--list-oracle") {
      list = true;
    } else if ((a == "-o" || a == "--output") && hasNext) {
      output = argv[++i];
    } else if (a == "--size" && hasNext) {
      if (!parseSize(argv[++i], &vp))
        return fail(std::string("--size '") + argv[i] + "': give WxH, 1 to 8192 each");
    } else if (a == "--oracle" && hasNext) {
      oracleName = argv[++i];
    } else if (a == "--write-scene" && hasNext) {
      sceneOut = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option or missing value: '" + a + "'");
    } else if (scenePath.empty()) {
      scenePath = a;
    } else {
      return fail("more than one SCENE: '" + scenePath + "' and '" + a + "'");
    }
  }
  try {
#if SHADELAB_WEBGL_WITH_ORACLE
    if (list) {
      for (const oracle::OracleScene& s : oracle::oracleScenes()) std::printf("%s\n", s.name.c_str());
      return 0;
    }
#else
    if (list || !oracleName.empty())
      return fail("built without the Mesa oracle (SHADELAB_BUILD_ORACLE=OFF): no oracle scenes");
#endif
    if (output.empty()) return fail("-o DRAWLIST.json is required");
    if (vp.width == 0) return fail("--size WxH is required");
    if (scenePath.empty() == oracleName.empty()) return fail("give either SCENE or --oracle NAME");
    LoadOptions load;
    load.viewport = vp;
    std::string source = scenePath;
#if SHADELAB_WEBGL_WITH_ORACLE
    if (!oracleName.empty()) {
      if (sceneOut.empty()) return fail("--oracle needs --write-scene FILE.gltf (verify reads that file)");
      const oracle::OracleScene* found = nullptr;
      const std::vector<oracle::OracleScene> all = oracle::oracleScenes();
      for (const oracle::OracleScene& s : all)
        if (s.name == oracleName) found = &s;
      if (!found) return fail("no oracle scene '" + oracleName + "' (--list-oracle lists them)");
      writeTextFileAtomically(
          sceneOut,
          webgl::sceneAsGltf(found->scene, "shadelab-webgl-drawlist (oracle scene " + oracleName + ")")
                  .dump() +
              "\n");
      const Scene loaded = loadScene(sceneOut, load);
      const std::string diff = webgl::sceneDifference(found->scene, loaded, vp);
      if (!diff.empty())
        return fail(sceneOut + " does not read back as oracle scene '" + oracleName + "': " + diff);
      scenePath = sceneOut;
      source = "oracle:" + oracleName;
    }
#endif
    if (!sceneOut.empty() && oracleName.empty()) return fail("--write-scene is for --oracle scenes");
    const Scene scene = loadScene(scenePath, load);
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
    writeTextFileAtomically(output, webgl::drawList(scene, vp, source).dump() + "\n");
  } catch (const InputError& e) {
    std::fprintf(stderr, "shadelab-webgl-drawlist: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadelab-webgl-drawlist: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
