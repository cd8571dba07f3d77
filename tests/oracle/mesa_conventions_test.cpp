// What Mesa (llvmpipe through OSMesa) does where GL 2.1 leaves room, measured against exact
// double-precision references, so that shadelab's rasterizer knows what "agree with GL" means:
//  * the fill rule for edges through pixel centres,
//  * Gouraud colours interpolated perspective-correctly,
//  * fog evaluated per fragment from the interpolated eye-plane distance, also when flat
//    shading,
//  * the loader's strip and fan expansion (winding and provoking vertex, last and first)
//    against GL's own GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN.
#include <gtest/gtest.h>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "src/core/image/image_io.h"
#include "tests/oracle/mesa_renderer.h"
#include "tests/oracle/oracle_scenes.h"
#include "tests/support/base64.h"
#include "tests/support/scene_builders.h"
#include "tests/support/temp_dir.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/shading/shading_context.h"

namespace shadelab::oracle {

using namespace test;  // tests/support/

namespace {

int q8(double c) {
  return int(quantize8(float(c)));
}

Scene unlitScene(const Camera& camera) {
  Scene s;
  s.camera = camera;
  s.state.lighting = false;
  Material m;
  m.name = "white";
  m.doubleSided = true;
  m.front.diffuse = m.back.diffuse = {1, 1, 1, 1};
  s.materials.push_back(m);
  return s;
}

// A rectangle whose edges run exactly through pixel centres (x_w = 10.5 and 20.5, y_w = 10.5
// and 20.5 in GL window coordinates, exact in float under an orthographic camera). Which of the
// four edges' pixels are drawn is the fill rule.
TEST(oracle_mesa_conventions, FillRuleForEdgesThroughPixelCentres) {
  Camera ortho;
  ortho.projection = Camera::Projection::Orthographic;
  ortho.xmag = ortho.ymag = 1.0;
  ortho.znear = 0.5;
  ortho.zfar = 10.0;
  Scene s = unlitScene(ortho);
  const Viewport vp{32, 32};
  auto ndc = [&](double w, int size) { return 2.0 * w / size - 1.0; };
  Mesh q;
  q.name = "rectangle";
  q.material = 0;
  const double x0 = ndc(10.5, 32), x1 = ndc(20.5, 32), y0 = ndc(10.5, 32), y1 = ndc(20.5, 32);
  const std::uint32_t a = addVertex(q, {x0, y0, -2}, {0, 0, 1}), b = addVertex(q, {x1, y0, -2}, {0, 0, 1}),
                      c = addVertex(q, {x1, y1, -2}, {0, 0, 1}), d = addVertex(q, {x0, y1, -2}, {0, 0, 1});
  q.triangles.push_back({{a, b, c}, 2});
  q.triangles.push_back({{a, c, d}, 2});
  computeFacetNormals(q);
  s.meshes.push_back(q);
  const Image img = renderWithMesa(s, vp, true);
  auto covered = [&](int i, int glRow) { return img.at(i, fileRowFromGlRow(glRow, vp.height), 0) > 0.5f; };
  int minX = 99, maxX = -1, minY = 99, maxY = -1, count = 0;
  for (int j = 0; j < vp.height; ++j)
    for (int i = 0; i < vp.width; ++i)
      if (covered(i, j)) {
        minX = std::min(minX, i), maxX = std::max(maxX, i), minY = std::min(minY, j),
        maxY = std::max(maxY, j);
        ++count;
      }
  const bool left = minX == 10, right = maxX == 20, bottom = minY == 10, top = maxY == 20;
  std::printf(
      "Mesa fill rule (GL window coordinates, y up): left edge %s, right %s, bottom %s, "
      "top %s; %d pixels\n",
      left ? "drawn" : "not drawn", right ? "drawn" : "not drawn", bottom ? "drawn" : "not drawn",
      top ? "drawn" : "not drawn", count);
  // Each pixel centre on a shared boundary belongs to exactly one side: 10 x 10 pixels, one of
  // the left and right edges and one of the bottom and top edges drawn.
  EXPECT_EQ(count, 100);
  EXPECT_NE(left, right);
  EXPECT_NE(bottom, top);
  // Mesa 22.3 llvmpipe through OSMesa draws the left and the BOTTOM edge (GL's y up): that is
  // D3D's "top-left" rule in file rows (y down), not top-left in GL window coordinates. A
  // rasterizer that is to match llvmpipe on edges through pixel centres needs this one (softpipe
  // draws the right and top edges instead: raster's right-top ownership).
  if (mesaDescription().find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(left && !right) << "llvmpipe's left/right ownership changed";
    EXPECT_TRUE(bottom && !top) << "llvmpipe's bottom/top ownership changed";
  }
}

// The same rectangle drawn into a framebuffer object instead of OSMesa's buffer. Gallium picks
// the vertical half of its fill rule from the framebuffer's orientation (bottom_edge_rule), so
// this checks that on llvmpipe the rule in GL window coordinates is the same for both kinds of
// buffer, left and bottom edges drawn; on any driver, that each edge's samples go to one side.
TEST(oracle_mesa_conventions, FillRuleInAFramebufferObject) {
  const int size = 32;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  std::vector<unsigned char> window(std::size_t(size) * size * 4), fbo(window.size());
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, window.data(), GL_UNSIGNED_BYTE, size, size));
  auto genFramebuffers =
      reinterpret_cast<PFNGLGENFRAMEBUFFERSPROC>(OSMesaGetProcAddress("glGenFramebuffers"));
  auto bindFramebuffer =
      reinterpret_cast<PFNGLBINDFRAMEBUFFERPROC>(OSMesaGetProcAddress("glBindFramebuffer"));
  auto genRenderbuffers =
      reinterpret_cast<PFNGLGENRENDERBUFFERSPROC>(OSMesaGetProcAddress("glGenRenderbuffers"));
  auto bindRenderbuffer =
      reinterpret_cast<PFNGLBINDRENDERBUFFERPROC>(OSMesaGetProcAddress("glBindRenderbuffer"));
  auto renderbufferStorage =
      reinterpret_cast<PFNGLRENDERBUFFERSTORAGEPROC>(OSMesaGetProcAddress("glRenderbufferStorage"));
  auto framebufferRenderbuffer =
      reinterpret_cast<PFNGLFRAMEBUFFERRENDERBUFFERPROC>(OSMesaGetProcAddress("glFramebufferRenderbuffer"));
  ASSERT_TRUE(genFramebuffers && bindFramebuffer && genRenderbuffers && bindRenderbuffer &&
              renderbufferStorage && framebufferRenderbuffer);
  GLuint fb = 0, rb = 0;
  genFramebuffers(1, &fb);
  bindFramebuffer(GL_FRAMEBUFFER, fb);
  genRenderbuffers(1, &rb);
  bindRenderbuffer(GL_RENDERBUFFER, rb);
  renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size, size);
  framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  glViewport(0, 0, size, size);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();  // eye = NDC: x_w = (x + 1) 16
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  auto ndc = [&](double w) { return GLfloat(2.0 * w / size - 1.0); };
  glBegin(GL_QUADS);
  glVertex2f(ndc(10.5), ndc(10.5));
  glVertex2f(ndc(20.5), ndc(10.5));
  glVertex2f(ndc(20.5), ndc(20.5));
  glVertex2f(ndc(10.5), ndc(20.5));
  glEnd();
  glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, fbo.data());  // row 0 = GL row 0
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaDestroyContext(ctx);
  int minY = 99, maxY = -1, minX = 99, maxX = -1, count = 0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      if (fbo[(std::size_t(j) * size + i) * 4] > 127) {
        minX = std::min(minX, i), maxX = std::max(maxX, i), minY = std::min(minY, j),
        maxY = std::max(maxY, j);
        ++count;
      }
  std::printf(
      "Mesa fill rule in an FBO (GL window coordinates, y up): left %s, right %s, bottom %s, top %s; "
      "%d pixels\n",
      minX == 10 ? "drawn" : "not drawn", maxX == 20 ? "drawn" : "not drawn",
      minY == 10 ? "drawn" : "not drawn", maxY == 20 ? "drawn" : "not drawn", count);
  EXPECT_EQ(count, 100);
  EXPECT_TRUE((minX == 10 && maxX == 19) || (minX == 11 && maxX == 20));  // one of left and right
  EXPECT_TRUE((minY == 10 && maxY == 19) || (minY == 11 && maxY == 20));  // one of bottom and top
  // llvmpipe: the same rule as in OSMesa's buffer. (softpipe's vertical half follows the buffer's
  // orientation: bottom here, top in OSMesa's buffer.)
  if (mesaDescription().find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(minX == 10 && maxX == 19);
    EXPECT_TRUE(minY == 10 && maxY == 19);
  }
}

// Gouraud colours: Mesa's pixels equal the perspective-correct interpolation of the vertex
// colours at the pixel centre (within 1/255), not the screen-space one.
TEST(oracle_mesa_conventions, GouraudIsPerspectiveCorrect) {
  Scene s = unlitScene(oracleCamera());
  const Viewport vp{160, 120};
  Mesh t;
  t.name = "receding triangle";
  t.material = 0;
  const std::array<glm::dvec3, 3> p = {glm::dvec3{-2.0, -1.0, -1.5}, glm::dvec3{3.0, -1.2, -14.0},
                                       glm::dvec3{-1.0, 2.5, -9.0}};
  const std::array<glm::dvec4, 3> col = {glm::dvec4{1, 0, 0, 1}, glm::dvec4{0, 1, 0, 1},
                                         glm::dvec4{0, 0, 1, 1}};
  for (int k = 0; k < 3; ++k) addVertex(t, p[k], {0, 0, 1}, [&, k](const glm::dvec3&) { return col[k]; });
  t.triangles.push_back({{0, 1, 2}, 2});
  computeFacetNormals(t);
  s.meshes.push_back(t);
  const Image img = renderWithMesa(s, vp, false);

  std::array<glm::dvec3, 3> w;
  std::array<double, 3> wClip;
  for (int k = 0; k < 3; ++k) w[k] = windowFromEye(s.camera, vp, p[k], &wClip[k]);
  const double area = (w[1].x - w[0].x) * (w[2].y - w[0].y) - (w[2].x - w[0].x) * (w[1].y - w[0].y);
  long inside = 0, perspectiveOff = 0, screenOff = 0;
  int worst = 0;
  for (int j = 0; j < vp.height; ++j)
    for (int i = 0; i < vp.width; ++i) {
      const double x = i + 0.5, y = j + 0.5;
      std::array<double, 3> l;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3& b = w[(k + 1) % 3];
        const glm::dvec3& c = w[(k + 2) % 3];
        l[k] = ((b.x - x) * (c.y - y) - (c.x - x) * (b.y - y)) / area;
      }
      if (l[0] < 0.02 || l[1] < 0.02 || l[2] < 0.02) continue;  // away from the edges
      ++inside;
      double sum = 0.0;
      for (int k = 0; k < 3; ++k) sum += l[k] / wClip[k];
      const float* got = img.pixel(i, fileRowFromGlRow(j, vp.height));
      int dPersp = 0, dScreen = 0;
      for (int ch = 0; ch < 3; ++ch) {
        double persp = 0.0, screen = 0.0;
        for (int k = 0; k < 3; ++k) {
          persp += (l[k] / wClip[k]) / sum * col[k][ch];
          screen += l[k] * col[k][ch];
        }
        dPersp = std::max(dPersp, std::abs(q8(persp) - q8(got[ch])));
        dScreen = std::max(dScreen, std::abs(q8(screen) - q8(got[ch])));
      }
      worst = std::max(worst, dPersp);
      perspectiveOff += dPersp > 1;
      screenOff += dScreen > 1;
    }
  std::printf(
      "Gouraud: %ld interior pixels; off the perspective-correct value by >1/255: %ld (max %d); "
      "off the screen-space value: %ld\n",
      inside, perspectiveOff, worst, screenOff);
  EXPECT_GT(inside, 1000);
  EXPECT_EQ(perspectiveOff, 0);
  EXPECT_GT(screenOff, inside / 4);  // the test can tell the two apart
}

// Fog with flat shading: the colour is the provoking vertex's, but the fog factor is
// evaluated per fragment at the fragment's own eye-plane distance |z_eye| (Mesa interpolates
// the fog coordinate and computes f per fragment), not taken from the provoking vertex and not
// interpolated from per-vertex factors.
TEST(oracle_mesa_conventions, FogIsPerFragmentAtTheFragmentsDepthEvenWhenFlat) {
  for (FogMode mode : {FogMode::Linear, FogMode::Exp, FogMode::Exp2}) {
    Scene s = unlitScene(oracleCamera());
    s.state.fog.mode = mode;
    s.state.fog.color = {0.2, 0.9, 0.6};
    s.state.fog.start = 1.0;
    // The far vertex (|z| = 14) beyond the end: linear fog's factor clamps there, so it is not
    // linear in the fog coordinate across the triangle and interpolated per-vertex factors differ
    // from the per-fragment ones (unclamped, linear fog could not tell them apart).
    s.state.fog.end = 10.0;
    s.state.fog.density = mode == FogMode::Exp ? 0.18 : 0.12;
    const Viewport vp{160, 120};
    Mesh t;
    t.name = "receding triangle";
    t.material = 0;
    const std::array<glm::dvec3, 3> p = {glm::dvec3{-2.0, -1.0, -1.5}, glm::dvec3{3.0, -1.2, -14.0},
                                         glm::dvec3{-1.0, 2.5, -9.0}};
    const glm::dvec4 c{0.9, 0.3, 0.1, 1.0};
    for (int k = 0; k < 3; ++k) addVertex(t, p[k], {0, 0, 1}, [&](const glm::dvec3&) { return c; });
    t.triangles.push_back({{0, 1, 2}, 2});
    computeFacetNormals(t);
    s.meshes.push_back(t);
    const gl::FogParams<double> fog = makeFogParams<double>(s.state.fog);
    for (bool flat : {true, false}) {
      const Image img = renderWithMesa(s, vp, flat);
      std::array<glm::dvec3, 3> w;
      std::array<double, 3> wClip, fVertex;
      for (int k = 0; k < 3; ++k) {
        w[k] = windowFromEye(s.camera, vp, p[k], &wClip[k]);
        fVertex[k] = gl::fogFactor(fog, gl::fogDistance(fog, p[k]));
      }
      const double area = (w[1].x - w[0].x) * (w[2].y - w[0].y) - (w[2].x - w[0].x) * (w[1].y - w[0].y);
      long inside = 0, fragmentOff = 0, vertexOff = 0;
      int worst = 0;
      for (int j = 0; j < vp.height; ++j)
        for (int i = 0; i < vp.width; ++i) {
          const double x = i + 0.5, y = j + 0.5;
          std::array<double, 3> l;
          for (int k = 0; k < 3; ++k) {
            const glm::dvec3& b = w[(k + 1) % 3];
            const glm::dvec3& cc = w[(k + 2) % 3];
            l[k] = ((b.x - x) * (cc.y - y) - (cc.x - x) * (b.y - y)) / area;
          }
          if (l[0] < 0.02 || l[1] < 0.02 || l[2] < 0.02) continue;
          ++inside;
          double sum = 0.0;
          for (int k = 0; k < 3; ++k) sum += l[k] / wClip[k];
          glm::dvec3 pEye(0.0);
          double fInterp = 0.0;
          for (int k = 0; k < 3; ++k) {
            pEye += (l[k] / wClip[k]) / sum * p[k];
            fInterp += (l[k] / wClip[k]) / sum * fVertex[k];
          }
          const glm::dvec3 perFragment =
              gl::applyFog(fog, glm::dvec3(c), gl::fogFactor(fog, gl::fogDistance(fog, pEye)));
          const glm::dvec3 perVertex = gl::applyFog(fog, glm::dvec3(c), fInterp);
          const float* got = img.pixel(i, fileRowFromGlRow(j, vp.height));
          int dF = 0, dV = 0;
          for (int ch = 0; ch < 3; ++ch) {
            dF = std::max(dF, std::abs(q8(perFragment[ch]) - q8(got[ch])));
            dV = std::max(dV, std::abs(q8(perVertex[ch]) - q8(got[ch])));
          }
          worst = std::max(worst, dF);
          fragmentOff += dF > 1;
          vertexOff += dV > 1;
        }
      const char* name = mode == FogMode::Linear ? "linear" : mode == FogMode::Exp ? "exp" : "exp2";
      std::printf(
          "fog %s %s: %ld interior pixels; off per-fragment fog by >1/255: %ld (max %d); off "
          "interpolated per-vertex factors: %ld\n",
          name, flat ? "flat" : "smooth", inside, fragmentOff, worst, vertexOff);
      EXPECT_GT(inside, 1000);
      EXPECT_EQ(fragmentOff, 0) << name;
      // The test can tell the two apart: per-vertex factors would fail it.
      EXPECT_GT(vertexOff, inside / 10) << name;
    }
  }
}

// ---- the loader's strips and fans against GL's own ----

struct RawPrimitive {
  GLenum mode;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec4> colors;
};

// A .gltf with the primitives (positions and colours only, no indices), an identity camera
// node (so eye space is world space), lighting off and the given provoking vertex.
std::string writeGltf(const std::vector<RawPrimitive>& prims, bool provokingFirst, const std::string& path) {
  std::vector<unsigned char> bin;
  std::string views, accessors, primitives;
  int index = 0;
  auto append = [&](const void* data, std::size_t size, const std::string& type, int count,
                    const std::string& minmax) {
    const std::size_t offset = bin.size();
    const auto* b = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), b, b + size);
    if (index) views += ",", accessors += ",";
    views += "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
             ",\"byteLength\":" + std::to_string(size) + "}";
    accessors += "{\"bufferView\":" + std::to_string(index) +
                 ",\"componentType\":5126,\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" +
                 minmax + "}";
    return index++;
  };
  for (std::size_t k = 0; k < prims.size(); ++k) {
    const RawPrimitive& p = prims[k];
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& v : p.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    char mm[256];
    std::snprintf(mm, sizeof mm, ",\"min\":[%.9g,%.9g,%.9g],\"max\":[%.9g,%.9g,%.9g]", lo.x, lo.y, lo.z, hi.x,
                  hi.y, hi.z);
    const int pos = append(p.positions.data(), p.positions.size() * sizeof(glm::vec3), "VEC3",
                           int(p.positions.size()), mm);
    const int col =
        append(p.colors.data(), p.colors.size() * sizeof(glm::vec4), "VEC4", int(p.colors.size()), "");
    if (k) primitives += ",";
    primitives += "{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                  ",\"COLOR_0\":" + std::to_string(col) +
                  "},\"mode\":" + std::to_string(p.mode == GL_TRIANGLE_STRIP ? 5 : 6) + ",\"material\":0}";
  }
  const std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"SHADELAB_fixed_function\"],"
      "\"extensions\":{\"SHADELAB_fixed_function\":{\"lighting\":false,\"provokingVertex\":\"" +
      std::string(provokingFirst ? "first" : "last") +
      "\"}},"
      "\"scene\":0,\"scenes\":[{\"nodes\":[0,1]}],"
      "\"nodes\":[{\"name\":\"camera\",\"camera\":0},{\"name\":\"strips\",\"mesh\":0}],"
      "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.785398163,\"znear\":0.5,\"zfar\":"
      "50}}],"
      "\"materials\":[{\"name\":\"one-sided\"}],"
      "\"meshes\":[{\"primitives\":[" +
      primitives +
      "]}],"
      "\"buffers\":[{\"byteLength\":" +
      std::to_string(bin.size()) + ",\"uri\":\"data:application/octet-stream;base64," + base64Encode(bin) +
      "\"}],"
      "\"bufferViews\":[" +
      views + "],\"accessors\":[" + accessors + "]}";
  std::ofstream(path) << json;
  return path;
}

std::vector<unsigned char> drawNatively(const std::vector<RawPrimitive>& prims, const Scene& s,
                                        const Viewport& vp, bool provokingFirst) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  std::vector<unsigned char> buf(std::size_t(vp.width) * vp.height * 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, vp.width, vp.height)) {
    ADD_FAILURE() << "OSMesa context";
    return buf;
  }
  glViewport(0, 0, vp.width, vp.height);
  glDisable(GL_DITHER);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);  // a wrong winding would show
  glShadeModel(GL_FLAT);
  if (provokingFirst) {
    auto provoking = reinterpret_cast<void (*)(GLenum)>(OSMesaGetProcAddress("glProvokingVertex"));
    EXPECT_NE(provoking, nullptr);
    if (provoking) provoking(GL_FIRST_VERTEX_CONVENTION);
  }
  glMatrixMode(GL_PROJECTION);
  const glm::dmat4 m = s.camera.clipFromEye(vp);
  GLdouble pm[16];
  for (int c = 0; c < 16; ++c) pm[c] = m[c / 4][c % 4];
  glLoadMatrixd(pm);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (const RawPrimitive& p : prims) {
    glBegin(p.mode);
    for (std::size_t v = 0; v < p.positions.size(); ++v) {
      glColor4fv(&p.colors[v].x);
      glVertex3fv(&p.positions[v].x);
    }
    glEnd();
  }
  glFinish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaDestroyContext(ctx);
  return buf;
}

TEST(oracle_mesa_conventions, LoadedStripsAndFansDrawAsGlDrawsThem) {
  std::vector<RawPrimitive> prims(2);
  prims[0].mode = GL_TRIANGLE_STRIP;
  for (int i = 0; i < 11; ++i) {
    prims[0].positions.push_back({-1.8f + 0.3f * i, (i % 2 == 0) ? -0.3f : -1.0f, -3.0f - 0.15f * i});
    prims[0].colors.push_back({float(i * 37 % 11) / 10.0f, float(i * 53 % 7) / 6.0f, float(i) / 10.0f, 1.0f});
  }
  prims[1].mode = GL_TRIANGLE_FAN;
  prims[1].positions.push_back({0.0f, 0.6f, -3.5f});
  prims[1].colors.push_back({1, 1, 1, 1});
  for (int i = 0; i < 8; ++i) {
    const float a = 0.45f * i;
    prims[1].positions.push_back({1.0f * std::cos(a), 0.6f + 0.6f * std::sin(a), -3.5f + 0.2f * std::sin(a)});
    prims[1].colors.push_back({float(i) / 7.0f, 1.0f - float(i) / 7.0f, float(i % 3) / 2.0f, 1.0f});
  }
  const Viewport vp{160, 120};
  const std::filesystem::path dir = tempDir("oracle-strips");
  for (bool first : {false, true}) {
    const std::string path =
        writeGltf(prims, first, (dir / (first ? "strips_first.gltf" : "strips_last.gltf")).string());
    LoadOptions options;
    options.viewport = vp;
    const Scene s = loadScene(path, options);
    ASSERT_EQ(s.meshes.size(), 2u);
    const Image loaded = renderWithMesa(s, vp, true);
    const std::vector<unsigned char> native = drawNatively(prims, s, vp, first);
    long differing = 0, covered = 0;
    for (int j = 0; j < vp.height; ++j)
      for (int i = 0; i < vp.width; ++i) {
        const unsigned char* q = &native[(std::size_t(j) * vp.width + i) * 4];
        const float* e = loaded.pixel(i, fileRowFromGlRow(j, vp.height));
        bool diff = false;
        for (int c = 0; c < 3; ++c) diff |= quantize8(e[c]) != q[c];
        differing += diff;
        covered += (q[0] | q[1] | q[2]) != 0;
      }
    std::printf("loader strips/fans, provoking %s: %ld covered pixels, %ld differ from GL's own\n",
                first ? "first" : "last", covered, differing);
    EXPECT_GT(covered, 1500);
    EXPECT_EQ(differing, 0) << (first ? "provokingVertex first" : "provokingVertex last");
  }
}

}  // namespace
}  // namespace shadelab::oracle
