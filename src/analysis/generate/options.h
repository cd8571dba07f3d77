// The command-line vocabulary of `shadelab scene`: turns option texts ("1,0.5,0", "spot:...",
// "linear:1:10") into the option structs of scenes.h. Lives in the library, not in the CLI,
// so tests check the messages users see.
//
// Every parse error is an InputError naming the option, what was wrong and what to write
// instead. Range checks that need the whole scene (a camera on its target, a non-convex
// polygon) are made by the make*Scene functions, with the same kind of message.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "src/analysis/generate/scenes.h"

namespace shadelab::generate {

// The common options as typed; an empty string means "not given".
struct CommonArgs {
  std::string cameraPos, lookAt, up, yfov, znear, zfar, ortho;
  std::vector<std::string> lights;
  std::string lightAttenuation, lightAmbient, lightDiffuse, lightSpecular;
  std::string diffuse, ambient, specular, emission, shininess, backDiffuse;
  bool doubleSided = false;
  bool localViewer = false, twoSide = false, noLighting = false, noNormalize = false;
  std::string specularModel, fog, fogColor, fogDistance, colorMaterial, colorMaterialFace;
  std::string provoking, background, globalAmbient;
  std::string translate, scale, rotate;  // the object node's transform
  std::vector<std::string> areaLights;
};

CommonOptions commonOptionsFrom(const CommonArgs& args);

// Building blocks (each throws InputError naming `option`).
double parseNumber(const std::string& text, const std::string& option);
// Exactly `count` comma-separated finite numbers.
std::vector<double> parseNumberList(const std::string& text, const std::string& option, std::size_t count,
                                    const std::string& example);
// Any number (>= 1) of comma-separated finite numbers.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);
glm::dvec2 parseVec2(const std::string& text, const std::string& option, const std::string& example);
glm::dvec3 parseVec3(const std::string& text, const std::string& option, const std::string& example);
// "r,g,b" (alpha 1) or "r,g,b,a".
glm::dvec4 parseColor(const std::string& text, const std::string& option);
// "NxM" with whole numbers >= 1.
glm::ivec2 parseCells(const std::string& text, const std::string& option);
// "directional:dx,dy,dz", "point:x,y,z", "spot:x,y,z:dx,dy,dz:cutoffDeg:exponent".
LightSpec parseLight(const std::string& text);
// "linear:start:end", "exp:density", "exp2:density", "depthcue:near:far:nearScale:farScale".
void parseFog(const std::string& text, Fog& fog);
// "x,y;x,y;..." (polygon vertices in the z = 0 plane).
std::vector<glm::dvec2> parseVertices(const std::string& text, const std::string& option);
Pattern parsePattern(const std::string& text, const std::string& option);
// --rotate: "DEG" (about +Z) or "X,Y,Z" (degrees about X, then Y, then Z); Euler degrees.
glm::dvec3 parseRotation(const std::string& text, const std::string& option);
// --scale: "S" (uniform) or "SX,SY,SZ".
glm::dvec3 parseScale(const std::string& text, const std::string& option);
// --area-light: "X,Y,Z:W,H" or "X,Y,Z:W,H:M,N" (position, rectangle size, emulation grid).
AreaLightSpec parseAreaLight(const std::string& text);
// --corners: four "x,y,z" points separated by ';'.
void parseCorners(const std::string& text, const std::string& option, glm::dvec3 corners[4]);

}  // namespace shadelab::generate
