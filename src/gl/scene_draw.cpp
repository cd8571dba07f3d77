#include "src/gl/scene_draw.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "src/core/math/vecmath.h"
#include "src/core/shading/shading_context.h"

namespace shadelab::gl {
namespace {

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

}  // namespace

void throwOnGlError(const std::string& where) {
  const GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  std::string all = glErrorName(e);
  for (GLenum more = glGetError(); more != GL_NO_ERROR; more = glGetError()) all += ", " + glErrorName(more);
  throw std::runtime_error("GL: " + all + " after " + where);
}

bool hasExtension(const char* name) {
  const char* all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!all) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(all, name); p; p = std::strstr(p + n, name))
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

namespace {

void color4(GLenum light, GLenum pname, const glm::dvec4& c) {
  const GLfloat v[4] = {GLfloat(c.x), GLfloat(c.y), GLfloat(c.z), GLfloat(c.w)};
  glLightfv(light, pname, v);
}

void requireRange(double value, double lo, double hi, const std::string& what) {
  if (!(value >= lo && value <= hi))
    throw UndrawableScene(what + " = " + std::to_string(value) +
                                " is outside GL's range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "]");
}

// A light's parameters with the mistakes applied; `positionGl` and `directionGl` are in the
// frame of the modelview current at the call (GL 2.1 §2.14.2 carries them to eye space with it).
void setLight(GLenum id, const Light& light, const glm::dvec4& positionGl, const glm::dvec3& directionGl,
              const Mistakes& mistakes) {
  glEnable(id);
  color4(id, GL_AMBIENT, light.ambient);
  color4(id, GL_DIFFUSE, light.diffuse);
  color4(id, GL_SPECULAR, mistakes.noSpecular ? glm::dvec4(0.0, 0.0, 0.0, 1.0) : light.specular);
  const GLfloat pos[4] = {GLfloat(positionGl.x), GLfloat(positionGl.y), GLfloat(positionGl.z),
                          GLfloat(positionGl.w)};
  glLightfv(id, GL_POSITION, pos);
  const GLfloat dir[3] = {GLfloat(directionGl.x), GLfloat(directionGl.y), GLfloat(directionGl.z)};
  glLightfv(id, GL_SPOT_DIRECTION, dir);
  requireRange(light.spotExponent, 0.0, 128.0, "spot exponent of light '" + light.name + "'");
  glLightf(id, GL_SPOT_EXPONENT, mistakes.noSpotExponent ? 0.0f : GLfloat(light.spotExponent));
  if (light.spotCutoffDegrees != 180.0)
    requireRange(light.spotCutoffDegrees, 0.0, 90.0, "spot cutoff of light '" + light.name + "'");
  glLightf(id, GL_SPOT_CUTOFF, GLfloat(light.spotCutoffDegrees));
  const glm::dvec3 att = mistakes.noAttenuation ? glm::dvec3(1.0, 0.0, 0.0) : light.attenuation;
  glLightf(id, GL_CONSTANT_ATTENUATION, GLfloat(att.x));
  glLightf(id, GL_LINEAR_ATTENUATION, GLfloat(att.y));
  glLightf(id, GL_QUADRATIC_ATTENUATION, GLfloat(att.z));
}

// A double matrix as GL's column-major floats, rounded as an application holding floats has them.
void loadMatrixAsFloats(const glm::dmat4& m, bool multiply) {
  GLfloat f[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) f[c * 4 + r] = GLfloat(m[c][r]);
  if (multiply)
    glMultMatrixf(f);
  else
    glLoadMatrixf(f);
}

void setMaterialFace(GLenum face, const MaterialFace& m, const std::string& name, bool noEmission) {
  auto put = [face](GLenum pname, const glm::dvec4& c) {
    const GLfloat v[4] = {GLfloat(c.x), GLfloat(c.y), GLfloat(c.z), GLfloat(c.w)};
    glMaterialfv(face, pname, v);
  };
  put(GL_AMBIENT, m.ambient);
  put(GL_DIFFUSE, m.diffuse);
  put(GL_SPECULAR, m.specular);
  put(GL_EMISSION, noEmission ? glm::dvec4(0.0, 0.0, 0.0, 1.0) : m.emission);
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

void setUpGlobalState(const Scene& scene, const Viewport& vp, const DrawOptions& options) {
  const bool flat = options.flat;
  const Mistakes& mistakes = options.mistakes;
  const bool application = options.transforms == Transforms::Application;
  const glm::dmat4& worldFromEye = scene.camera.worldFromEye;
  const glm::dmat4 eyeFromWorld = glm::inverse(worldFromEye);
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
  glm::dmat4 clipFromEye = scene.camera.clipFromEye(vp);
  if (options.rotated180) {
    // Clip x and y negated: window positions turned about the viewport's centre, winding kept.
    clipFromEye = glm::dmat4(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                             glm::dvec4(0, 0, 0, 1)) *
                  scene.camera.clipFromEye(vp);
  }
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
      throw UndrawableScene("the Phong specular model is not in GL");
    glEnable(GL_LIGHTING);
    const glm::dvec4 globalAmbient =
        mistakes.noGlobalAmbient ? glm::dvec4(0.0, 0.0, 0.0, 1.0) : st.lightModelAmbient;
    const GLfloat ambient[4] = {GLfloat(globalAmbient.x), GLfloat(globalAmbient.y), GLfloat(globalAmbient.z),
                                GLfloat(globalAmbient.w)};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st.localViewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, st.twoSide ? GL_TRUE : GL_FALSE);

    std::vector<Light> lights = scene.lights;
    for (const AreaLight& a : scene.areaLights)
      for (const Light& l : a.emulation()) lights.push_back(l);
    GLint maxLights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &maxLights);
    if (lights.size() > std::size_t(maxLights))
      throw UndrawableScene(std::to_string(lights.size()) +
                                  " lights (area emulation included), GL has " + std::to_string(maxLights));
    // The frame the lights are given in: eye space under the identity (the oracle's own draws),
    // world space under the view matrix (an application), or world space under the identity
    // (the mistake).
    const bool worldCoordinates = application || mistakes.lightsInWorldSpace;
    if (application && !mistakes.lightsInWorldSpace)
      loadMatrixAsFloats(eyeFromWorld, false);
    else
      glLoadIdentity();
    const std::size_t enabled = mistakes.firstLights >= 0
                                    ? std::min(lights.size(), std::size_t(mistakes.firstLights))
                                    : lights.size();
    for (std::size_t i = 0; i < enabled; ++i) {
      const Light& l = lights[i];
      const glm::dvec4 position = worldCoordinates ? worldFromEye * l.positionEye : l.positionEye;
      const glm::dvec3 direction =
          worldCoordinates ? glm::dmat3(worldFromEye) * l.spotDirectionEye : l.spotDirectionEye;
      setLight(GLenum(GL_LIGHT0 + i), l, position, direction, mistakes);
    }
    for (GLint i = GLint(enabled); i < maxLights; ++i) glDisable(GLenum(GL_LIGHT0 + i));
  } else {
    glDisable(GL_LIGHTING);
  }
  // The modelview the meshes are drawn under (each multiplies its worldFromModel onto it).
  if (application)
    loadMatrixAsFloats(eyeFromWorld, false);
  else
    glLoadIdentity();

  const Fog& fog = st.fog;
  if (fog.mode == FogMode::None) {
    glDisable(GL_FOG);
  } else {
    glEnable(GL_FOG);
    switch (fog.mode) {
      case FogMode::Linear: glFogi(GL_FOG_MODE, GL_LINEAR); break;
      case FogMode::Exp: glFogi(GL_FOG_MODE, GL_EXP); break;
      case FogMode::Exp2: glFogi(GL_FOG_MODE, GL_EXP2); break;
      default: throw UndrawableScene("depth-cue fog is not in GL");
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
      if (!nv) throw UndrawableScene("radial fog needs GL_NV_fog_distance");
      glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV);
    } else if (nv) {
      glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_PLANE_ABSOLUTE_NV);
    }
  }
  throwOnGlError("global state");
}

GLuint upload(GLenum target, const void* data, std::size_t bytes) {
  GLuint name = 0;
  glGenBuffers(1, &name);
  glBindBuffer(target, name);
  glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  return name;
}

// The arrays of one mesh's draw call: corners rotated so that the provoking one comes last;
// normals negated when `negateNormals` (the back-face pass below). Indexed (one entry per
// vertex, the triangles as index triples) when `indexed` and the mesh has vertex normals, so
// GL transforms and lights each vertex once as an application would; de-indexed otherwise (the
// oracle's own draws, and meshes whose corners have different facet normals). In `modelSpace`
// (Transforms::Application) positions and normals are the model's: each carried back through
// the inverse of the transform that brought it to eye space, in double, then rounded to float.
// With `polygons` (GL_POLYGON draws), the mesh's polygons follow its other triangles in the
// de-indexed arrays, each a run of its vertices in order (polygonFirsts, polygonCounts).
struct MeshArrays {
  std::vector<GLfloat> positions, normals, colors;
  std::vector<GLuint> indices;
  GLsizei triangleVertices = 0;
  std::vector<GLint> polygonFirsts;
  std::vector<GLsizei> polygonCounts;
};

MeshArrays meshArrays(const Scene& scene, const Mesh& mesh, bool colorArray, bool negateNormals, bool indexed,
                      bool modelSpace, bool polygons) {
  const SceneState& st = scene.state;
  MeshArrays a;
  const double sign = negateNormals ? -1.0 : 1.0;
  const glm::dmat4 modelFromEye = modelSpace ? glm::inverse(mesh.eyeFromModel) : glm::dmat4(1.0);
  const glm::dmat3 modelFromNormalEye = modelSpace ? glm::inverse(mesh.normalEyeFromModel) : glm::dmat3(1.0);
  auto vertex = [&](std::uint32_t v, const glm::dvec3& nrmEye) {
    const glm::dvec3 p =
        modelSpace ? transformPoint(modelFromEye, mesh.positionsEye[v]) : mesh.positionsEye[v];
    const glm::dvec3 nrm = modelSpace ? modelFromNormalEye * nrmEye : nrmEye;
    a.positions.insert(a.positions.end(), {GLfloat(p.x), GLfloat(p.y), GLfloat(p.z)});
    a.normals.insert(a.normals.end(), {GLfloat(sign * nrm.x), GLfloat(sign * nrm.y), GLfloat(sign * nrm.z)});
    if (!colorArray) return;
    const glm::dvec4 vc = mesh.hasVertexColors() ? mesh.colors[v] : glm::dvec4(1.0);
    if (st.lighting) {
      a.colors.insert(a.colors.end(), {GLfloat(vc.x), GLfloat(vc.y), GLfloat(vc.z), GLfloat(vc.w)});
    } else {
      const glm::dvec3 u = unlitColor<double>(scene, mesh, vc);
      a.colors.insert(a.colors.end(), {GLfloat(u.x), GLfloat(u.y), GLfloat(u.z), 1.0f});
    }
  };
  const bool drawPolygons = polygons && !mesh.polygons.empty();
  if (indexed && mesh.hasVertexNormals() && !drawPolygons) {
    for (std::uint32_t v = 0; v < mesh.positionsEye.size(); ++v) vertex(v, mesh.normalsEye[v]);
    a.indices.reserve(mesh.triangles.size() * 3);
    for (const Triangle& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) a.indices.push_back(tri.v[(tri.provoking + 1 + std::uint32_t(k)) % 3]);
    return a;
  }
  // The triangles a polygon draws are not drawn again as triangles.
  std::vector<bool> inPolygon(drawPolygons ? mesh.triangles.size() : 0, false);
  for (const Polygon& poly : drawPolygons ? mesh.polygons : std::vector<Polygon>{})
    for (std::uint32_t t = poly.firstTriangle; t < poly.firstTriangle + poly.count - 2; ++t) inPolygon[t] = true;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (drawPolygons && inPolygon[t]) continue;
    const Triangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int c = int((tri.provoking + 1 + std::uint32_t(k)) % 3);  // provoking corner last
      vertex(tri.v[c], mesh.cornerNormalEye(t, c));
    }
  }
  a.triangleVertices = GLsizei(a.positions.size() / 3);
  if (!drawPolygons) return a;
  for (const Polygon& poly : mesh.polygons) {
    a.polygonFirsts.push_back(GLint(a.positions.size() / 3));
    a.polygonCounts.push_back(GLsizei(poly.count));
    // A planar polygon: without vertex normals, every vertex takes its first fan triangle's facet normal.
    for (std::uint32_t i = 0; i < poly.count; ++i) {
      const std::uint32_t v = mesh.polygonVertices[poly.first + i];
      vertex(v, mesh.hasVertexNormals() ? mesh.normalsEye[v] : mesh.facetNormalsEye[poly.firstTriangle]);
    }
  }
  return a;
}

// What one draw of a mesh needs besides the mesh: the buffers of warm frames (or none), and
// whether the arrays are the model's (Transforms::Application).
struct DrawContext {
  BufferCache* cache = nullptr;
  bool modelSpace = false;
  bool polygons = true;  // GL_POLYGON for the polygons extension's polygons
  bool workAroundMesaBugs = true;
  bool noEmission = false;
};

void drawTriangles(const Scene& scene, const Mesh& mesh, bool colorArray, bool negateNormals,
                   const DrawContext& ctx) {
  BufferCache* cache = ctx.cache;
  if (cache && ctx.modelSpace) throw std::logic_error("scene_draw: buffers hold eye-space arrays only");
  MeshArrays arrays;
  BufferCache::Buffers* buffers = cache ? cache->find(&mesh, colorArray, negateNormals) : nullptr;
  if (!buffers) {
    arrays = meshArrays(scene, mesh, colorArray, negateNormals, /*indexed=*/cache != nullptr, ctx.modelSpace,
                        ctx.polygons);
    if (cache) {
      BufferCache::Buffers& b = cache->add(&mesh, colorArray, negateNormals);
      b.position =
          upload(GL_ARRAY_BUFFER, arrays.positions.data(), arrays.positions.size() * sizeof(GLfloat));
      b.normal = upload(GL_ARRAY_BUFFER, arrays.normals.data(), arrays.normals.size() * sizeof(GLfloat));
      if (colorArray)
        b.color = upload(GL_ARRAY_BUFFER, arrays.colors.data(), arrays.colors.size() * sizeof(GLfloat));
      if (!arrays.indices.empty())
        b.index =
            upload(GL_ELEMENT_ARRAY_BUFFER, arrays.indices.data(), arrays.indices.size() * sizeof(GLuint));
      b.count = arrays.indices.empty() ? arrays.triangleVertices : GLsizei(arrays.indices.size());
      b.polygonFirsts.assign(arrays.polygonFirsts.begin(), arrays.polygonFirsts.end());
      b.polygonCounts.assign(arrays.polygonCounts.begin(), arrays.polygonCounts.end());
      throwOnGlError("uploading the buffers of " + mesh.name);
      buffers = &b;
    }
  }
  // From the buffers (pointer arguments are offsets) or from the client arrays.
  auto source = [&](GLuint buffer, const std::vector<GLfloat>& data) -> const GLvoid* {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    return buffers ? nullptr : data.data();
  };
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, source(buffers ? buffers->position : 0, arrays.positions));
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, source(buffers ? buffers->normal : 0, arrays.normals));
  if (colorArray) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, source(buffers ? buffers->color : 0, arrays.colors));
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  const bool indexed = buffers ? buffers->index != 0 : !arrays.indices.empty();
  if (indexed) {
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers ? buffers->index : 0);
    glDrawElements(GL_TRIANGLES, buffers ? buffers->count : GLsizei(arrays.indices.size()), GL_UNSIGNED_INT,
                   buffers ? nullptr : arrays.indices.data());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  } else {
    const GLsizei triangleVertices = buffers ? buffers->count : arrays.triangleVertices;
    if (triangleVertices > 0) glDrawArrays(GL_TRIANGLES, 0, triangleVertices);
    const std::vector<GLint>& firsts = buffers ? buffers->polygonFirsts : arrays.polygonFirsts;
    const std::vector<GLsizei>& counts = buffers ? buffers->polygonCounts : arrays.polygonCounts;
    if (!firsts.empty()) glMultiDrawArrays(GL_POLYGON, firsts.data(), counts.data(), GLsizei(firsts.size()));
  }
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

void drawMeshHere(const Scene& scene, const Mesh& mesh, const DrawContext& ctx) {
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
    drawTriangles(scene, mesh, /*colorArray=*/true, false, ctx);
    return;
  }
  setMaterialFace(GL_FRONT, mat.front, mat.name, ctx.noEmission);
  setMaterialFace(GL_BACK, mat.back, mat.name, ctx.noEmission);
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
  if (ctx.workAroundMesaBugs && backFacesVisible && bugBites) {
    glEnable(GL_CULL_FACE);
    setColorMaterial(frontTracks, GL_FRONT, frontMode);
    drawTriangles(scene, mesh, frontTracks, false, ctx);  // front-facing triangles only

    glDisable(GL_COLOR_MATERIAL);
    setMaterialFace(GL_FRONT, mat.back, mat.name, ctx.noEmission);
    glFrontFace(GL_CW);  // the back-facing triangles are now the front ones
    setColorMaterial(true, GL_FRONT, backMode);
    drawTriangles(scene, mesh, true, /*negateNormals=*/true, ctx);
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
  drawTriangles(scene, mesh, frontTracks || backTracks, false, ctx);
}

// In application mode the mesh's own transform goes on the view matrix for its draw.
void drawMesh(const Scene& scene, const Mesh& mesh, const DrawContext& ctx) {
  if (!ctx.modelSpace) {
    drawMeshHere(scene, mesh, ctx);
    return;
  }
  glPushMatrix();
  loadMatrixAsFloats(scene.camera.worldFromEye * mesh.eyeFromModel, /*multiply=*/true);  // worldFromModel
  drawMeshHere(scene, mesh, ctx);
  glPopMatrix();
  throwOnGlError("the modelview of " + mesh.name);
}

}  // namespace

BufferCache::~BufferCache() {
  for (auto& [key, b] : buffers_) {
    const GLuint names[4] = {b.position, b.normal, b.color, b.index};
    glDeleteBuffers(4, names);
  }
}

BufferCache::Buffers* BufferCache::find(const Mesh* mesh, bool colorArray, bool negateNormals) {
  auto it = buffers_.find({mesh, colorArray, negateNormals});
  return it == buffers_.end() ? nullptr : &it->second;
}

BufferCache::Buffers& BufferCache::add(const Mesh* mesh, bool colorArray, bool negateNormals) {
  return buffers_[{mesh, colorArray, negateNormals}];
}

void setUpState(const Scene& scene, const Viewport& viewport, const DrawOptions& options) {
  setUpGlobalState(scene, viewport, options);
}

void drawFrame(const Scene& scene, const DrawOptions& options, BufferCache* cache) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  DrawContext ctx;
  ctx.cache = cache;
  ctx.modelSpace = options.transforms == Transforms::Application;
  ctx.polygons = !options.polygonsAsTriangles;
  ctx.workAroundMesaBugs = options.workAroundMesaBugs;
  ctx.noEmission = options.mistakes.noEmission;
  for (const Mesh& mesh : scene.meshes) drawMesh(scene, mesh, ctx);
  glFinish();
  throwOnGlError("glFinish");
}

Image readColor(const Viewport& vp) {
  std::vector<std::uint8_t> px(std::size_t(vp.width) * std::size_t(vp.height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, vp.width, vp.height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  throwOnGlError("glReadPixels");
  Image image = Image::rgb(vp.width, vp.height);
  for (int j = 0; j < vp.height; ++j)
    for (int i = 0; i < vp.width; ++i) {
      const std::uint8_t* p = &px[(std::size_t(j) * std::size_t(vp.width) + std::size_t(i)) * 4];
      float* out = image.pixel(i, fileRowFromGlRow(j, vp.height));
      for (int c = 0; c < 3; ++c) out[c] = float(p[c]) / 255.0f;
    }
  return image;
}

Image turned(const Image& in) {
  Image out = Image::rgb(in.width(), in.height());
  for (int y = 0; y < in.height(); ++y)
    for (int x = 0; x < in.width(); ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = in.at(in.width() - 1 - x, in.height() - 1 - y, c);
  return out;
}

DriverStrings driverStrings() {
  auto get = [](GLenum name) {
    const char* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return {get(GL_VENDOR), get(GL_RENDERER), get(GL_VERSION)};
}

}  // namespace shadelab::gl
