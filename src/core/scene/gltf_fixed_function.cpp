#include "src/core/scene/gltf_fixed_function.h"

#include <cmath>

namespace shadelab::gltf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxExponent = 1e6;  // shininess and spotExponent (§3, §4)

// The five material keys of one face, over `face` (which holds the defaults to keep).
void readFaceKeys(const JsonNode& o, MaterialFace& face) {
  face.ambient = o["ambient"].vec4Or(face.ambient);
  face.diffuse = o["diffuse"].vec4Or(face.diffuse);
  face.specular = o["specular"].vec4Or(face.specular);
  face.emission = o["emission"].vec4Or(face.emission);
  if (o["shininess"].present()) face.shininess = o["shininess"].numberIn(0.0, kMaxExponent, "in [0, 1e6]");
}

// The GL light keys shared by punctual lights with the extension and area lights, over `l`.
void readGlLightKeys(const JsonNode& o, Light& l) {
  l.ambient = o["ambient"].vec4Or(l.ambient);
  l.diffuse = o["diffuse"].vec4Or(l.diffuse);
  l.specular = o["specular"].vec4Or(l.specular);
  const JsonNode att = o["attenuation"];
  if (att.present()) {
    l.attenuation = att.vec3();
    for (int i = 0; i < 3; ++i)
      if (l.attenuation[i] < 0.0)
        att[std::size_t(i)].fail("is negative; attenuation factors (k0, k1, k2) must be >= 0");
    if (l.attenuation == glm::dvec3(0.0))
      att.fail(
          "is (0, 0, 0), which divides by zero; set k0 = 1 for no attenuation or k2 = 1 "
          "for inverse-square falloff");
  }
  if (o["spotExponent"].present())
    l.spotExponent = o["spotExponent"].numberIn(0.0, kMaxExponent, "in [0, 1e6]");
  const JsonNode cutoff = o["spotCutoff"];
  if (cutoff.present()) {
    const double c = cutoff.number();
    if (!((c >= 0.0 && c <= 90.0) || c == 180.0)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.9g", c);
      cutoff.fail(std::string("is ") + buf +
                  "; a spot cutoff is in degrees, in [0, 90], or exactly 180 for no spot");
    }
    l.spotCutoffDegrees = c;
  }
}

// A colour factor of glTF's material schema, whose components it bounds to [0, 1].
template <class Vec>
Vec unitFactor(const JsonNode& node, const Vec& fallback) {
  Vec v = fallback;
  if constexpr (Vec::length() == 4)
    v = node.vec4Or(fallback);
  else
    v = node.vec3Or(fallback);
  for (int i = 0; i < Vec::length(); ++i)
    if (!(v[i] >= 0.0 && v[i] <= 1.0))
      node[std::size_t(i)].numberIn(0.0, 1.0, "in [0, 1] (the glTF 2.0 material schema's bounds)");
  return v;
}

}  // namespace

MaterialInfo readMaterial(const JsonNode& m, std::vector<std::string>& warnings) {
  m.expectObject();
  MaterialInfo info;
  Material& mat = info.material;
  mat.name = m["name"].stringOr("");
  mat.doubleSided = m["doubleSided"].booleanOr(false);
  const JsonNode pbr = m["pbrMetallicRoughness"];
  pbr.expectObjectIfPresent();
  info.baseColorFactor = unitFactor(pbr["baseColorFactor"], glm::dvec4(1.0));
  const glm::dvec3 emissiveFactor = unitFactor(m["emissiveFactor"], glm::dvec3(0.0));
  // KHR_materials_emissive_strength scales the emissive factor past glTF's [0, 1] bound.
  const JsonNode strengthExt = m["extensions"][kEmissiveStrengthExtension];
  strengthExt.expectObjectIfPresent();
  const JsonNode strength = strengthExt["emissiveStrength"];
  const glm::dvec3 emissive =
      emissiveFactor *
      (strength.present() ? strength.numberIn(0.0, 1e300, ">= 0 (KHR_materials_emissive_strength)") : 1.0);
  info.usesTextures = pbr.has("baseColorTexture") || pbr.has("metallicRoughnessTexture") ||
                      m.has("normalTexture") || m.has("occlusionTexture") || m.has("emissiveTexture");

  const JsonNode ext = m["extensions"][kExtension];
  if (!ext.present()) {
    // Plain glTF (§3): ambient = diffuse = baseColorFactor, no specular, glTF emission.
    MaterialFace f;
    f.ambient = info.baseColorFactor;
    f.diffuse = info.baseColorFactor;
    f.specular = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    f.emission = glm::dvec4(emissive, 1.0);
    f.shininess = 0.0;
    mat.front = mat.back = f;
    mat.hasExtension = false;
    return info;
  }
  ext.expectObject();
  ext.warnUnknownKeys({"front", "back", "ambient", "diffuse", "specular", "emission", "shininess"}, warnings);
  if (strength.present())
    warnings.push_back(strength.file() + ": " + strength.path() +
                       " is not used: a material with the SHADELAB_fixed_function extension takes its "
                       "emission from the extension");
  mat.hasExtension = true;
  // GL defaults, then the keys meaning both faces, then the front's own; the back starts from
  // the resolved front (§3: keys absent from back come from front).
  MaterialFace front;
  readFaceKeys(ext, front);
  const JsonNode frontNode = ext["front"];
  frontNode.expectObjectIfPresent();
  frontNode.warnUnknownKeys({"ambient", "diffuse", "specular", "emission", "shininess"}, warnings);
  readFaceKeys(frontNode, front);
  MaterialFace back = front;
  const JsonNode backNode = ext["back"];
  backNode.expectObjectIfPresent();
  backNode.warnUnknownKeys({"ambient", "diffuse", "specular", "emission", "shininess"}, warnings);
  readFaceKeys(backNode, back);
  mat.front = front;
  mat.back = back;
  return info;
}

PunctualLightInfo readPunctualLight(const JsonNode& o, std::vector<std::string>& warnings) {
  o.expectObject();
  PunctualLightInfo info;
  Light& l = info.light;
  l.name = o["name"].stringOr("");
  const int type = o["type"].enumeration({"directional", "point", "spot"});
  l.type = type == 0 ? LightType::Directional : (type == 1 ? LightType::Point : LightType::Spot);
  const glm::dvec3 color = o["color"].vec3Or(glm::dvec3(1.0));
  const double intensity = o["intensity"].present() ? o["intensity"].numberIn(0.0, 1e300, ">= 0") : 1.0;
  if (o["range"].present()) {
    o["range"].positive();
    info.hasRange = true;
  }
  double outerConeDegrees = 45.0;
  if (l.type == LightType::Spot) {
    const JsonNode spot = o["spot"];
    if (!spot.present())
      spot.fail(
          "missing; KHR_lights_punctual requires a spot object on a spot light (write "
          "\"spot\": {} for the default cone of pi/4)");
    spot.expectObject();
    const JsonNode inner = spot["innerConeAngle"], outer = spot["outerConeAngle"];
    const double innerRadians = inner.present() ? inner.numberIn(0.0, kPi / 2, "in [0, pi/2] radians") : 0.0;
    const double outerRadians =
        outer.present() ? outer.numberIn(0.0, kPi / 2, "in [0, pi/2] radians") : kPi / 4;
    // KHR_lights_punctual: 0 <= innerConeAngle < outerConeAngle <= pi/2.
    if (!(innerRadians < outerRadians)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "is %.9g, not below outerConeAngle %.9g%s", innerRadians, outerRadians,
                    outer.present() ? "" : " (its default, pi/4)");
      (inner.present() ? inner : outer)
          .fail(std::string(inner.present() ? buf : "is 0, but innerConeAngle (0) must be below it") +
                "; KHR_lights_punctual requires 0 <= innerConeAngle < outerConeAngle <= pi/2");
    }
    outerConeDegrees = outerRadians * 180.0 / kPi;
  }

  const JsonNode ext = o["extensions"][kExtension];
  if (!ext.present()) {
    // §4 without the extension.
    l.ambient = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    l.diffuse = l.specular = glm::dvec4(color * intensity, 1.0);
    l.attenuation = l.type == LightType::Directional ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
    l.spotExponent = 0.0;
    l.spotCutoffDegrees = l.type == LightType::Spot ? outerConeDegrees : 180.0;
    return info;
  }
  ext.expectObject();
  ext.warnUnknownKeys({"ambient", "diffuse", "specular", "attenuation", "spotExponent", "spotCutoff"},
                      warnings);
  // With the extension color and intensity are ignored; absent keys take the GL defaults,
  // except that a glTF spot keeps its outerConeAngle as the cutoff (only color and intensity
  // are overridden by the extension).
  l.ambient = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  l.diffuse = l.specular = glm::dvec4(1.0);
  l.attenuation = glm::dvec3(1.0, 0.0, 0.0);
  l.spotExponent = 0.0;
  l.spotCutoffDegrees = l.type == LightType::Spot ? outerConeDegrees : 180.0;
  readGlLightKeys(ext, l);
  return info;
}

AreaLightInfo readAreaLight(const JsonNode& o, std::vector<std::string>& warnings) {
  o.expectObject();
  o.warnUnknownKeys(
      {"size", "emulation", "ambient", "diffuse", "specular", "attenuation", "spotExponent", "spotCutoff"},
      warnings);
  AreaLightInfo info;
  const JsonNode size = o["size"];
  info.size = size.vec2();
  for (int i = 0; i < 2; ++i)
    if (!(info.size[i] > 0.0)) size[std::size_t(i)].fail("must be positive: the rectangle's edge length");
  const JsonNode emu = o["emulation"];
  if (emu.present()) {
    if (!emu.isArray() || emu.arraySizeIfPresent() != 2)
      emu.fail("must be an array of 2 positive integers [m, n]");
    int mn[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const JsonNode e = emu[i];
      const Json* v = e.raw();
      const bool integral =
          v->is_number_integer() || (v->is_number_float() && std::isfinite(v->get<double>()) &&
                                     v->get<double>() == std::floor(v->get<double>()));
      if (!integral || e.number() < 1.0 || e.number() > 4096.0)
        e.fail(
            "must be a positive integer (1 to 4096): the number of emulating point lights "
            "along this edge");
      mn[i] = int(e.number());
    }
    info.areaLight.emulationM = mn[0];
    info.areaLight.emulationN = mn[1];
  }
  Light& l = info.areaLight.pointLight;
  l.type = LightType::Point;
  l.ambient = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  l.diffuse = l.specular = glm::dvec4(1.0);
  l.attenuation = glm::dvec3(1.0, 0.0, 0.0);
  l.spotExponent = 0.0;
  l.spotCutoffDegrees = 180.0;
  readGlLightKeys(o, l);
  if (l.hasSpot()) l.type = LightType::Spot;
  return info;
}

Surface readSurface(const JsonNode& o, std::vector<std::string>& warnings) {
  o.expectObject();
  Surface s;
  const int type = o["type"].enumeration({"sphere", "cylinder", "torus", "bilinear", "subdivision"});
  s.type = Surface::Type(type);
  auto axis = [&] {
    const glm::dvec3 a = o["axis"].vec3Or(glm::dvec3(0.0, 1.0, 0.0));
    const double len = glm::length(a);
    if (!(len > 1e-12)) o["axis"].fail("is the zero vector; give the axis direction");
    return a / len;
  };
  switch (s.type) {
    case Surface::Type::Sphere:
      o.warnUnknownKeys({"type", "center", "radius"}, warnings);
      s.center = o["center"].vec3Or(glm::dvec3(0.0));
      s.radius = o["radius"].positive();
      break;
    case Surface::Type::Cylinder:
      o.warnUnknownKeys({"type", "center", "axis", "radius", "height"}, warnings);
      s.center = o["center"].vec3Or(glm::dvec3(0.0));
      s.axis = axis();
      s.radius = o["radius"].positive();
      s.height = o["height"].positive();
      break;
    case Surface::Type::Torus:
      o.warnUnknownKeys({"type", "center", "axis", "major", "minor"}, warnings);
      s.center = o["center"].vec3Or(glm::dvec3(0.0));
      s.axis = axis();
      s.majorRadius = o["major"].positive();
      s.minorRadius = o["minor"].positive();
      break;
    case Surface::Type::Bilinear:
    case Surface::Type::Subdivision: o.warnUnknownKeys({"type"}, warnings); break;
  }
  return s;
}

SceneState readSceneState(const JsonNode& ext, std::vector<std::string>& warnings) {
  SceneState s;
  if (!ext.present()) return s;
  ext.expectObject();
  ext.warnUnknownKeys({"lighting", "lightModel", "specular", "colorMaterial", "normalize", "provokingVertex",
                       "fog", "background"},
                      warnings);
  s.lighting = ext["lighting"].booleanOr(true);
  const JsonNode lm = ext["lightModel"];
  lm.expectObjectIfPresent();
  lm.warnUnknownKeys({"ambient", "localViewer", "twoSide"}, warnings);
  s.lightModelAmbient = lm["ambient"].vec4Or(s.lightModelAmbient);
  s.localViewer = lm["localViewer"].booleanOr(false);
  s.twoSide = lm["twoSide"].booleanOr(false);
  if (ext["specular"].present())
    s.specular =
        ext["specular"].enumeration({"blinn", "phong"}) == 0 ? SpecularModel::Blinn : SpecularModel::Phong;
  const JsonNode cm = ext["colorMaterial"];
  if (cm.present()) {
    cm.expectObject();
    cm.warnUnknownKeys({"face", "mode"}, warnings);
    s.colorMaterial.enabled = true;
    if (cm["face"].present())
      s.colorMaterial.face = Face(cm["face"].enumeration({"front", "back", "front_and_back"}));
    if (cm["mode"].present())
      s.colorMaterial.mode = ColorMaterialMode(
          cm["mode"].enumeration({"ambient", "diffuse", "specular", "emission", "ambient_and_diffuse"}));
  }
  s.normalize = ext["normalize"].booleanOr(true);
  if (ext["provokingVertex"].present())
    s.provokingVertex = ext["provokingVertex"].enumeration({"last", "first"}) == 0 ? ProvokingVertex::Last
                                                                                   : ProvokingVertex::First;
  const JsonNode fog = ext["fog"];
  if (fog.present()) {
    fog.expectObject();
    fog.warnUnknownKeys(
        {"mode", "color", "start", "end", "density", "near", "far", "nearScale", "farScale", "distance"},
        warnings);
    Fog& f = s.fog;
    // GL's default fog mode is EXP when a fog object names none.
    static const FogMode kModes[] = {FogMode::Linear, FogMode::Exp, FogMode::Exp2, FogMode::DepthCue};
    f.mode = fog["mode"].present() ? kModes[fog["mode"].enumeration({"linear", "exp", "exp2", "depthcue"})]
                                   : FogMode::Exp;
    f.color = fog["color"].vec3Or(glm::dvec3(0.0));
    f.start = fog["start"].numberOr(0.0);
    f.end = fog["end"].numberOr(1.0);
    f.density = fog["density"].present() ? fog["density"].numberIn(0.0, 1e300, ">= 0") : 1.0;
    f.nearDistance = fog["near"].numberOr(0.0);
    f.farDistance = fog["far"].numberOr(1.0);
    f.nearScale = fog["nearScale"].numberOr(1.0);
    f.farScale = fog["farScale"].numberOr(0.0);
    if (fog["distance"].present())
      f.distance = fog["distance"].enumeration({"eye_plane", "radial"}) == 0 ? FogDistance::EyePlane
                                                                             : FogDistance::Radial;
    if (f.mode == FogMode::Linear && f.start == f.end)
      fog["end"].fail("equals start; linear fog divides by (end - start), so make them differ");
    if (f.mode == FogMode::DepthCue && f.farDistance < f.nearDistance)
      fog["far"].fail("is less than near; depth cue needs near <= far");
  }
  s.background = ext["background"].vec3Or(glm::dvec3(0.0));
  return s;
}

}  // namespace shadelab::gltf
