#include "src/analysis/generate/options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "src/core/util/error.h"

namespace shadelab::generate {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  while (true) {
    const auto end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

double parseNumber(const std::string& text, const std::string& option) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const double value = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(value))
    throw InputError("", option, "'" + text + "' is not a finite number");
  return value;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& part : split(text, ',')) values.push_back(parseNumber(part, option));
  return values;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option, std::size_t count,
                                    const std::string& example) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != count)
    throw InputError(
        "", option,
        "'" + text + "' needs " + std::to_string(count) + " comma-separated numbers, e.g. " + example);
  std::vector<double> values;
  for (const std::string& part : parts) {
    try {
      values.push_back(parseNumber(part, option));
    } catch (const InputError&) {
      throw InputError("", option,
                       "'" + text + "': '" + part + "' is not a finite number; write " +
                           std::to_string(count) + " numbers, e.g. " + example);
    }
  }
  return values;
}

glm::dvec2 parseVec2(const std::string& text, const std::string& option, const std::string& example) {
  const auto v = parseNumberList(text, option, 2, example);
  return {v[0], v[1]};
}

glm::dvec3 parseVec3(const std::string& text, const std::string& option, const std::string& example) {
  const auto v = parseNumberList(text, option, 3, example);
  return {v[0], v[1], v[2]};
}

glm::dvec4 parseColor(const std::string& text, const std::string& option) {
  const std::size_t n = split(text, ',').size();
  const auto v = parseNumberList(text, option, n == 4 ? 4 : 3, "1,0.5,0 (r,g,b) or 1,0.5,0,1 (r,g,b,a)");
  return {v[0], v[1], v[2], n == 4 ? v[3] : 1.0};
}

glm::ivec2 parseCells(const std::string& text, const std::string& option) {
  int n = 0, m = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &n, &x, &m, &extra) != 3 || (x != 'x' && x != 'X') || n < 1 ||
      m < 1)
    throw InputError("", option,
                     "'" + text + "' is not a cell count; write NxM with whole numbers >= 1, e.g. 8x8");
  return {n, m};
}

LightSpec parseLight(const std::string& text) {
  const std::string option = "--light";
  const std::vector<std::string> parts = split(text, ':');
  const std::string usage =
      "write directional:DX,DY,DZ (the way the light travels), point:X,Y,Z, or "
      "spot:X,Y,Z:DX,DY,DZ:CUTOFF_DEGREES:EXPONENT";
  LightSpec light;
  const std::string& type = parts[0];
  if (type == "directional" && parts.size() == 2) {
    light.type = LightType::Directional;
    light.direction = parseVec3(parts[1], option, "directional:-1,-1,-1");
  } else if (type == "point" && parts.size() == 2) {
    light.type = LightType::Point;
    light.position = parseVec3(parts[1], option, "point:0,2,2");
  } else if (type == "spot" && parts.size() == 5) {
    light.type = LightType::Spot;
    light.position = parseVec3(parts[1], option, "spot:0,0,3:0,0,-1:30:2");
    light.direction = parseVec3(parts[2], option, "spot:0,0,3:0,0,-1:30:2");
    light.spotCutoffDegrees = parseNumber(parts[3], option);
    light.spotExponent = parseNumber(parts[4], option);
  } else {
    throw InputError("", option, "'" + text + "' is not a light; " + usage);
  }
  if (light.type != LightType::Point && light.direction == glm::dvec3(0.0))
    throw InputError("", option, "'" + text + "': the direction must not be the zero vector");
  if (light.type == LightType::Spot) {
    if (!(light.spotCutoffDegrees >= 0.0 && light.spotCutoffDegrees <= 90.0))
      throw InputError("", option, "'" + text + "': the spot cutoff must be 0 to 90 degrees");
    if (!(light.spotExponent >= 0.0 && light.spotExponent <= 1e6))
      throw InputError("", option, "'" + text + "': the spot exponent must be 0 to 1e6 (GL stops at 128)");
  }
  return light;
}

void parseFog(const std::string& text, Fog& fog) {
  const std::string option = "--fog";
  const std::vector<std::string> p = split(text, ':');
  const std::string usage =
      "write linear:START:END, exp:DENSITY, exp2:DENSITY or depthcue:NEAR:FAR:NEARSCALE:FARSCALE";
  const auto number = [&](std::size_t i) {
    try {
      return parseNumber(p[i], option);
    } catch (const InputError&) {
      throw InputError("", option, "'" + text + "': '" + p[i] + "' is not a finite number; " + usage);
    }
  };
  if (p[0] == "linear" && p.size() == 3) {
    fog.mode = FogMode::Linear;
    fog.start = number(1);
    fog.end = number(2);
  } else if ((p[0] == "exp" || p[0] == "exp2") && p.size() == 2) {
    fog.mode = p[0] == "exp" ? FogMode::Exp : FogMode::Exp2;
    fog.density = number(1);
  } else if (p[0] == "depthcue" && p.size() == 5) {
    fog.mode = FogMode::DepthCue;
    fog.nearDistance = number(1);
    fog.farDistance = number(2);
    fog.nearScale = number(3);
    fog.farScale = number(4);
  } else {
    throw InputError("", option, "'" + text + "' is not a fog; " + usage);
  }
}

std::vector<glm::dvec2> parseVertices(const std::string& text, const std::string& option) {
  std::vector<std::string> parts = split(text, ';');
  if (parts.size() > 1 && trim(parts.back()).empty()) parts.pop_back();  // a trailing ';'
  std::vector<glm::dvec2> vertices;
  for (const std::string& part : parts)
    vertices.push_back(parseVec2(part, option, "\"1,0;0,1;-1,0\" (x,y pairs separated by ';')"));
  return vertices;
}

Pattern parsePattern(const std::string& text, const std::string& option) {
  if (text == "none") return Pattern::None;
  if (text == "checker") return Pattern::Checker;
  if (text == "stripes") return Pattern::Stripes;
  throw InputError("", option, "'" + text + "' is not a pattern; write none, checker or stripes");
}

glm::dvec3 parseRotation(const std::string& text, const std::string& option) {
  const std::size_t n = split(text, ',').size();
  if (n == 1) return {0.0, 0.0, parseNumber(text, option)};
  return parseVec3(text, option, "45 (degrees about +Z) or 30,0,0 (degrees about X, then Y, then Z)");
}

glm::dvec3 parseScale(const std::string& text, const std::string& option) {
  const std::size_t n = split(text, ',').size();
  if (n == 1) return glm::dvec3(parseNumber(text, option));
  return parseVec3(text, option, "0.5 (uniform) or 1,2,1 (SX,SY,SZ)");
}

AreaLightSpec parseAreaLight(const std::string& text) {
  const std::string option = "--area-light";
  const std::string usage = "write X,Y,Z:W,H or X,Y,Z:W,H:M,N, e.g. 0,0,1.5:1,1:4,4";
  const std::vector<std::string> p = split(text, ':');
  if (p.size() != 2 && p.size() != 3)
    throw InputError("", option, "'" + text + "' is not an area light; " + usage);
  AreaLightSpec a;
  a.position = parseVec3(p[0], option, "0,0,1.5:1,1 (position X,Y,Z, then :W,H)");
  a.size = parseVec2(p[1], option, "0,0,1.5:1,1 (the rectangle's W,H after the position)");
  if (!(a.size.x > 0.0 && a.size.y > 0.0))
    throw InputError("", option,
                     "'" + text + "': the rectangle's width and height must be positive; " + usage);
  if (p.size() == 3) {
    int m = 0, n = 0;
    char comma = 0, extra = 0;
    if (std::sscanf(p[2].c_str(), "%d%c%d%c", &m, &comma, &n, &extra) != 3 || comma != ',' || m < 1 ||
        n < 1 || m > 4096 || n > 4096)
      throw InputError("", option,
                       "'" + text + "': the emulation grid '" + p[2] +
                           "' must be two whole numbers M,N from 1 to 4096; " + usage);
    a.emulation = {m, n};
  }
  return a;
}

void parseCorners(const std::string& text, const std::string& option, glm::dvec3 corners[4]) {
  std::vector<std::string> parts = split(text, ';');
  if (parts.size() > 1 && trim(parts.back()).empty()) parts.pop_back();
  const std::string example = "\"-1,-1,-0.5;1,-1,0.5;1,1,-0.5;-1,1,0.5\"";
  if (parts.size() != 4)
    throw InputError("", option,
                     "'" + text + "' has " + std::to_string(parts.size()) +
                         " corners; write four x,y,z points separated by ';', counter-clockwise, e.g. " +
                         example);
  for (int k = 0; k < 4; ++k) corners[k] = parseVec3(parts[k], option, example);
}

CommonOptions commonOptionsFrom(const CommonArgs& a) {
  CommonOptions o;
  // the object node's transform
  if (!a.translate.empty()) o.transform.translation = parseVec3(a.translate, "--translate", "0,1,0");
  if (!a.rotate.empty()) o.transform.rotationDegrees = parseRotation(a.rotate, "--rotate");
  if (!a.scale.empty()) o.transform.scale = parseScale(a.scale, "--scale");
  for (const std::string& l : a.areaLights) o.areaLights.push_back(parseAreaLight(l));

  // camera
  CameraSpec& cam = o.camera;
  if (!a.cameraPos.empty()) cam.position = parseVec3(a.cameraPos, "--camera-pos", "0,0,4");
  if (!a.lookAt.empty()) cam.lookAt = parseVec3(a.lookAt, "--look-at", "0,0,0");
  if (!a.up.empty()) cam.up = parseVec3(a.up, "--up", "0,1,0");
  if (!a.yfov.empty()) cam.yfovDegrees = parseNumber(a.yfov, "--yfov");
  if (!a.znear.empty()) cam.znear = parseNumber(a.znear, "--znear");
  if (!a.zfar.empty()) cam.zfar = parseNumber(a.zfar, "--zfar");
  if (!a.ortho.empty()) cam.orthoMag = parseVec2(a.ortho, "--ortho", "1.2,1.2 (xmag,ymag)");
  if (!a.yfov.empty() && cam.orthoMag)
    throw InputError("", "--yfov",
                     "an orthographic camera (--ortho) has no field of view; give one of the two");

  // lights
  LightsSpec& lights = o.lights;
  for (const std::string& l : a.lights) {
    if (l == "none") {
      lights.none = true;
      continue;
    }
    lights.lights.push_back(parseLight(l));
  }
  if (lights.none && !lights.lights.empty())
    throw InputError("", "--light", "'none' cannot be combined with other --light values");
  if (!a.lightAttenuation.empty())
    lights.attenuation = parseVec3(a.lightAttenuation, "--light-attenuation", "1,0,0 (k0,k1,k2)");
  if (!a.lightAmbient.empty()) lights.ambient = parseColor(a.lightAmbient, "--light-ambient");
  if (!a.lightDiffuse.empty()) lights.diffuse = parseColor(a.lightDiffuse, "--light-diffuse");
  if (!a.lightSpecular.empty()) lights.specular = parseColor(a.lightSpecular, "--light-specular");

  // material
  MaterialSpec& m = o.material;
  if (!a.diffuse.empty()) m.front.diffuse = parseColor(a.diffuse, "--diffuse");
  if (!a.ambient.empty()) m.front.ambient = parseColor(a.ambient, "--ambient");
  if (!a.specular.empty()) m.front.specular = parseColor(a.specular, "--specular");
  if (!a.emission.empty()) m.front.emission = parseColor(a.emission, "--emission");
  if (!a.shininess.empty()) m.front.shininess = parseNumber(a.shininess, "--shininess");
  if (!a.backDiffuse.empty()) m.backDiffuse = parseColor(a.backDiffuse, "--back-diffuse");
  m.doubleSided = a.doubleSided;

  // root state
  SceneState& s = o.state;
  s.lighting = !a.noLighting;
  s.localViewer = a.localViewer;
  s.twoSide = a.twoSide;
  s.normalize = !a.noNormalize;
  if (!a.specularModel.empty()) {
    if (a.specularModel == "blinn")
      s.specular = SpecularModel::Blinn;
    else if (a.specularModel == "phong")
      s.specular = SpecularModel::Phong;
    else
      throw InputError("", "--specular-model", "'" + a.specularModel + "': write blinn or phong");
  }
  if (!a.fog.empty()) parseFog(a.fog, s.fog);
  if (!a.fogColor.empty()) {
    if (a.fog.empty()) throw InputError("", "--fog-color", "needs --fog (the fog mode) as well");
    s.fog.color = glm::dvec3(parseColor(a.fogColor, "--fog-color"));
  }
  if (!a.fogDistance.empty()) {
    if (a.fog.empty()) throw InputError("", "--fog-distance", "needs --fog (the fog mode) as well");
    if (a.fogDistance == "eye_plane")
      s.fog.distance = FogDistance::EyePlane;
    else if (a.fogDistance == "radial")
      s.fog.distance = FogDistance::Radial;
    else
      throw InputError("", "--fog-distance", "'" + a.fogDistance + "': write eye_plane or radial");
  }
  if (!a.colorMaterial.empty()) {
    o.colorMaterialExplicit = true;
    ColorMaterial& cm = s.colorMaterial;
    const std::string& mode = a.colorMaterial;
    cm.enabled = mode != "none";
    if (mode == "none") {
    } else if (mode == "ambient")
      cm.mode = ColorMaterialMode::Ambient;
    else if (mode == "diffuse")
      cm.mode = ColorMaterialMode::Diffuse;
    else if (mode == "specular")
      cm.mode = ColorMaterialMode::Specular;
    else if (mode == "emission")
      cm.mode = ColorMaterialMode::Emission;
    else if (mode == "ambient_and_diffuse")
      cm.mode = ColorMaterialMode::AmbientAndDiffuse;
    else
      throw InputError(
          "", "--color-material",
          "'" + mode + "': write none, ambient, diffuse, specular, emission or ambient_and_diffuse");
  }
  if (!a.colorMaterialFace.empty()) {
    if (!s.colorMaterial.enabled)
      throw InputError("", "--color-material-face", "needs --color-material MODE as well");
    const std::string& f = a.colorMaterialFace;
    if (f == "front")
      s.colorMaterial.face = Face::Front;
    else if (f == "back")
      s.colorMaterial.face = Face::Back;
    else if (f == "front_and_back")
      s.colorMaterial.face = Face::FrontAndBack;
    else
      throw InputError("", "--color-material-face", "'" + f + "': write front, back or front_and_back");
  }
  if (!a.provoking.empty()) {
    if (a.provoking == "last")
      s.provokingVertex = ProvokingVertex::Last;
    else if (a.provoking == "first")
      s.provokingVertex = ProvokingVertex::First;
    else
      throw InputError("", "--provoking", "'" + a.provoking + "': write first or last");
  }
  if (!a.background.empty()) s.background = glm::dvec3(parseColor(a.background, "--background"));
  if (!a.globalAmbient.empty()) s.lightModelAmbient = parseColor(a.globalAmbient, "--global-ambient");
  return o;
}

}  // namespace shadelab::generate
