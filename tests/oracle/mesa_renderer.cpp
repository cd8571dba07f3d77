#include "tests/oracle/mesa_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/core/shading/shading_context.h"

namespace shadelab::oracle {
namespace {

using Clock = std::chrono::steady_clock;

// Owns one OSMesa context and its colour buffer; current for its lifetime.
class MesaContext {
 public:
  MesaContext(int width, int height) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_) throw std::runtime_error("OSMesaCreateContextExt failed");
    pixels_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    // Row 0 of the buffer is GL's bottom row (the OSMesa default, stated so it cannot drift).
    OSMesaPixelStore(OSMESA_Y_UP, 1);
  }
  ~MesaContext() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;

  // RGBA bytes, GL row j at offset j * width * 4.
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> pixels_;
};

std::string glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error " + std::to_string(e);
  }
}

void throwOnGlError(const std::string& where) {
  const GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  std::string all = glErrorName(e);
  for (GLenum more = glGetError(); more != GL_NO_ERROR; more = glGetError()) all += ", " + glErrorName(more);
  throw std::runtime_error("Mesa oracle: " + all + " after " + where);
}

bool hasExtension(const char* name) {
  const char* all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!all) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(all, name); p; p = std::strstr(p + n, name))
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

void color4(GLenum light, GLenum pname, const glm::dvec4& c) {
  const GLfloat v[4] = {GLfloat(c.x), GLfloat(c.y), GLfloat(c.z), GLfloat(c.w)};
  glLightfv(light, pname, v);
}

void requireRange(double value, double lo, double hi, const std::string& what) {
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument("Mesa oracle: " + what + " = " + std::to_string(value) +
                                " is outside GL's range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "]");
}

void setLight(GLenum id, const Light& light) {
  glEnable(id);
  color4(id, GL_AMBIENT, light.ambient);
  color4(id, GL_DIFFUSE, light.diffuse);
  color4(id, GL_SPECULAR, light.specular);
  const GLfloat pos[4] = {GLfloat(light.positionEye.x), GLfloat(light.positionEye.y),
                          GLfloat(light.positionEye.z), GLfloat(light.positionEye.w)};
  glLightfv(id, GL_POSITION, pos);  // modelview is the identity: eye space as given
  const GLfloat dir[3] = {GLfloat(light.spotDirectionEye.x), GLfloat(light.spotDirectionEye.y),
                          GLfloat(light.spotDirectionEye.z)};
  glLightfv(id, GL_SPOT_DIRECTION, dir);
  requireRange(light.spotExponent, 0.0, 128.0, "spot exponent of light '" + light.name + "'");
  glLightf(id, GL_SPOT_EXPONENT, GLfloat(light.spotExponent));
  if (light.spotCutoffDegrees != 180.0)
    requireRange(light.spotCutoffDegrees, 0.0, 90.0, "spot cutoff of light '" + light.name + "'");
  glLightf(id, GL_SPOT_CUTOFF, GLfloat(light.spotCutoffDegrees));
  glLightf(id, GL_CONSTANT_ATTENUATION, GLfloat(light.attenuation.x));
  glLightf(id, GL_LINEAR_ATTENUATION, GLfloat(light.attenuation.y));
  glLightf(id, GL_QUADRATIC_ATTENUATION, GLfloat(light.attenuation.z));
}

void setMaterialFace(GLenum face, const MaterialFace& m, const std::string& name) {
  auto put = [face](GLenum pname, const glm::dvec4& c) {
    const GLfloat v[4] = {GLfloat(c.x), GLfloat(c.y), GLfloat(c.z), GLfloat(c.w)};
    glMaterialfv(face, pname, v);
  };
  put(GL_AMBIENT, m.ambient);
  put(GL_DIFFUSE, m.diffuse);
  put(GL_SPECULAR, m.specular);
  put(GL_EMISSION, m.emission);
  requireRange(m.shininess, 0.0, 128.0, "shininess of material '" + name + "'");
  glMaterialf(face, GL_SHININESS, GLfloat(m.shininess));
}

GLenum glColorMaterialMode(ColorMaterialMode m) {
  switch (m) {
    case ColorMaterialMode::Ambient: return GL_AMBIENT;
    case ColorMaterialMode::Diffuse: return GL_DIFFUSE;
    case ColorMaterialMode::Specular: return GL_SPECULAR;
    case ColorMaterialMode::Emission: return GL_EMISSION;
    case ColorMaterialMode::AmbientAndDiffuse: return GL_AMBIENT_AND_DIFFUSE;
  }
  return GL_AMBIENT_AND_DIFFUSE;
}

void setupGlobalState(const Scene& scene, const Viewport& vp, bool flat) {
  const SceneState& st = scene.state;
  glViewport(0, 0, vp.width, vp.height);
  glDisable(GL_DITHER);  // on by default in GL; the comparison wants plain rounding
  glClearColor(GLfloat(st.background.x), GLfloat(st.background.y), GLfloat(st.background.z), 1.0f);
  glClearDepth(1.0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);

  glMatrixMode(GL_PROJECTION);
  const glm::dmat4 clipFromEye = scene.camera.clipFromEye(vp);
  GLdouble m[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c * 4 + r] = clipFromEye[c][r];  // column-major, as GL
  glLoadMatrixd(m);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  if (st.normalize)
    glEnable(GL_NORMALIZE);
  else
    glDisable(GL_NORMALIZE);

  if (st.lighting) {
    if (st.specular != SpecularModel::Blinn)
      throw std::invalid_argument("Mesa oracle: the Phong specular model is not in GL");
    glEnable(GL_LIGHTING);
    const GLfloat ambient[4] = {GLfloat(st.lightModelAmbient.x), GLfloat(st.lightModelAmbient.y),
                                GLfloat(st.lightModelAmbient.z), GLfloat(st.lightModelAmbient.w)};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st.localViewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, st.twoSide ? GL_TRUE : GL_FALSE);

    std::vector<Light> lights = scene.lights;
    for (const AreaLight& a : scene.areaLights)
      for (const Light& l : a.emulation()) lights.push_back(l);
    GLint maxLights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &maxLights);
    if (lights.size() > std::size_t(maxLights))
      throw std::invalid_argument("Mesa oracle: " + std::to_string(lights.size()) +
                                  " lights (area emulation included), GL has " + std::to_string(maxLights));
    for (std::size_t i = 0; i < lights.size(); ++i) setLight(GLenum(GL_LIGHT0 + i), lights[i]);
    for (GLint i = GLint(lights.size()); i < maxLights; ++i) glDisable(GLenum(GL_LIGHT0 + i));
  } else {
    glDisable(GL_LIGHTING);
  }

  const Fog& fog = st.fog;
  if (fog.mode == FogMode::None) {
    glDisable(GL_FOG);
  } else {
    glEnable(GL_FOG);
    switch (fog.mode) {
      case FogMode::Linear: glFogi(GL_FOG_MODE, GL_LINEAR); break;
      case FogMode::Exp: glFogi(GL_FOG_MODE, GL_EXP); break;
      case FogMode::Exp2: glFogi(GL_FOG_MODE, GL_EXP2); break;
      default: throw std::invalid_argument("Mesa oracle: depth-cue fog is not in GL");
    }
    const GLfloat color[4] = {GLfloat(fog.color.x), GLfloat(fog.color.y), GLfloat(fog.color.z), 1.0f};
    glFogfv(GL_FOG_COLOR, color);
    glFogf(GL_FOG_START, GLfloat(fog.start));
    glFogf(GL_FOG_END, GLfloat(fog.end));
    glFogf(GL_FOG_DENSITY, GLfloat(fog.density));
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glHint(GL_FOG_HINT, GL_NICEST);
    // The distance GL 2.1 leaves to the implementation: say which one, where Mesa lets us.
    const bool nv = hasExtension("GL_NV_fog_distance");
    if (fog.distance == FogDistance::Radial) {
      if (!nv) throw std::invalid_argument("Mesa oracle: radial fog needs GL_NV_fog_distance");
      glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV);
    } else if (nv) {
      glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_PLANE_ABSOLUTE_NV);
    }
  }
  throwOnGlError("global state");
}

// The corners of a mesh as de-indexed triangle arrays, corners rotated so that the provoking
// one comes last; normals negated when `negateNormals` (the back-face pass below).
void drawTriangles(const Scene& scene, const Mesh& mesh, bool colorArray, bool negateNormals) {
  const SceneState& st = scene.state;
  const std::size_t n = mesh.triangles.size() * 3;
  std::vector<GLfloat> positions, normals, colors;
  positions.reserve(n * 3);
  normals.reserve(n * 3);
  if (colorArray) colors.reserve(n * 4);
  const double sign = negateNormals ? -1.0 : 1.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int c = int((tri.provoking + 1 + std::uint32_t(k)) % 3);  // provoking corner last
      const std::uint32_t v = tri.v[c];
      const glm::dvec3& p = mesh.positionsEye[v];
      positions.insert(positions.end(), {GLfloat(p.x), GLfloat(p.y), GLfloat(p.z)});
      const glm::dvec3 nrm = sign * mesh.cornerNormalEye(t, c);
      normals.insert(normals.end(), {GLfloat(nrm.x), GLfloat(nrm.y), GLfloat(nrm.z)});
      if (colorArray) {
        const glm::dvec4 vc = mesh.hasVertexColors() ? mesh.colors[v] : glm::dvec4(1.0);
        if (st.lighting) {
          colors.insert(colors.end(), {GLfloat(vc.x), GLfloat(vc.y), GLfloat(vc.z), GLfloat(vc.w)});
        } else {
          const glm::dvec3 u = unlitColor<double>(scene, mesh, vc);
          colors.insert(colors.end(), {GLfloat(u.x), GLfloat(u.y), GLfloat(u.z), 1.0f});
        }
      }
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, normals.data());
  if (colorArray) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors.data());
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
  }
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(n));
  // Client arrays are read during the call; drop the pointers before the vectors go.
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  throwOnGlError("drawing " + mesh.name);
}

// Colour material for the faces in `faces` (GL_FRONT, GL_BACK or GL_FRONT_AND_BACK), or off.
// Off while the materials are set, so that the current colour cannot leak into them.
void setColorMaterial(bool on, GLenum faces, ColorMaterialMode mode) {
  if (!on) {
    glDisable(GL_COLOR_MATERIAL);
    return;
  }
  glColorMaterial(faces, glColorMaterialMode(mode));
  glEnable(GL_COLOR_MATERIAL);
}

void drawMesh(const Scene& scene, const Mesh& mesh, bool workAroundMesaBugs) {
  const SceneState& st = scene.state;
  const Material& mat = materialOf(scene, mesh);
  glDisable(GL_COLOR_MATERIAL);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  if (mat.doubleSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);

  if (!st.lighting) {
    drawTriangles(scene, mesh, /*colorArray=*/true, false);
    return;
  }
  setMaterialFace(GL_FRONT, mat.front, mat.name);
  setMaterialFace(GL_BACK, mat.back, mat.name);
  ColorMaterialMode frontMode{}, backMode{};
  const bool frontTracks = colorMaterialApplies(st, mesh, Face::Front, &frontMode);
  const bool backTracks = colorMaterialApplies(st, mesh, Face::Back, &backMode);

  // Mesa 22.3's fixed-function vertex program (ffvertex_prog.c, build_lighting) multiplies
  // the light colour by a per-vertex BACK material with writemask X only, so back faces whose
  // ambient, diffuse or specular track the vertex colour get only their red channel right
  // (oracle_mesa_bugs.BackFaceColorMaterialOnlyRedIsRight shows it). Where that would matter, draw the
  // back-facing triangles in a pass of their own as front faces — clockwise front, back material on the
  // front, normals negated — which is exactly what GL 2.1 defines for a back face with
  // two-sided lighting.
  const bool backFacesVisible = mat.doubleSided && st.twoSide;
  const bool bugBites = backTracks && backMode != ColorMaterialMode::Emission;
  if (workAroundMesaBugs && backFacesVisible && bugBites) {
    glEnable(GL_CULL_FACE);
    setColorMaterial(frontTracks, GL_FRONT, frontMode);
    drawTriangles(scene, mesh, frontTracks, false);  // front-facing triangles only

    glDisable(GL_COLOR_MATERIAL);
    setMaterialFace(GL_FRONT, mat.back, mat.name);
    glFrontFace(GL_CW);  // the back-facing triangles are now the front ones
    setColorMaterial(true, GL_FRONT, backMode);
    drawTriangles(scene, mesh, true, /*negateNormals=*/true);
    glFrontFace(GL_CCW);
    throwOnGlError("back-face pass of " + mesh.name);
    return;
  }
  GLenum faces = GL_FRONT_AND_BACK;
  if (frontTracks && !backTracks) faces = GL_FRONT;
  if (!frontTracks && backTracks) faces = GL_BACK;
  // Both faces track with one glColorMaterial call, so their modes are the scene's one mode.
  setColorMaterial(frontTracks || backTracks, faces, frontTracks ? frontMode : backMode);
  throwOnGlError("material of " + mesh.name);
  drawTriangles(scene, mesh, frontTracks || backTracks, false);
}

}  // namespace

Image renderWithMesa(const Scene& scene, const Viewport& vp, bool flat, MesaTiming* timing,
                     bool workAroundMesaBugs) {
  const Clock::time_point t0 = Clock::now();
  MesaContext context(vp.width, vp.height);
  setupGlobalState(scene, vp, flat);
  const Clock::time_point t1 = Clock::now();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (const Mesh& mesh : scene.meshes) drawMesh(scene, mesh, workAroundMesaBugs);
  glFinish();
  throwOnGlError("glFinish");
  const Clock::time_point t2 = Clock::now();
  if (timing) {
    timing->setupSeconds = std::chrono::duration<double>(t1 - t0).count();
    timing->drawSeconds = std::chrono::duration<double>(t2 - t1).count();
  }

  Image image = Image::rgb(vp.width, vp.height);
  const std::vector<std::uint8_t>& px = context.pixels();
  for (int j = 0; j < vp.height; ++j)
    for (int i = 0; i < vp.width; ++i) {
      const std::uint8_t* p = &px[(std::size_t(j) * std::size_t(vp.width) + std::size_t(i)) * 4];
      float* out = image.pixel(i, fileRowFromGlRow(j, vp.height));
      for (int c = 0; c < 3; ++c) out[c] = float(p[c]) / 255.0f;
    }
  return image;
}

std::string mesaDescription() {
  MesaContext context(1, 1);
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
}

}  // namespace shadelab::oracle
