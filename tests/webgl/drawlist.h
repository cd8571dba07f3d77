// The draw list: what a GL application hands its driver to draw a render-ready Scene, written
// as JSON for the WebGL 2 page (tests/webgl/fixed_function.js), which draws it the way
// fixed-function OpenGL 2.1 would.
//
// The mapping is the one the Mesa oracle draws with (tests/oracle/mesa_renderer.h), except
// that the geometry goes back to model space, as an application keeps it:
//  * per mesh, model-space positions: inverse(eyeFromModel) * positionsEye, rounded to float;
//    the modelview is the application's view matrix eyeFromWorld = inverse(camera.worldFromEye)
//    times the mesh's worldFromModel = worldFromEye * eyeFromModel, both rounded to float and
//    multiplied in float, as an application multiplies them; the projection is
//    camera.clipFromEye(viewport) in float;
//  * model-space normals: inverse(normalEyeFromModel) * the scene's eye-space normal, so that
//    GL's normal matrix (the inverse transpose of the modelview's upper 3x3, §2.11.3) gives
//    the scene's normal back; a mesh with vertex normals is drawn indexed, one without is
//    de-indexed with each triangle's facet normal at its three corners;
//  * each triangle's corners rotated cyclically so that Triangle::provoking comes last (GL's
//    and WebGL 2's provoking vertex for independent triangles, §2.14.7), keeping the winding;
//  * vertex colours where the mesh has them, else the current colour an application sets
//    with glColor (the front diffuse colour: what lighting off shows, shading_context.h
//    unlitColor);
//  * lights as GL holds them, in eye space, area lights as their m x n point-light emulation
//    (AreaLight::emulation);
//  * per mesh both material faces with GL's defaults applied, double-sidedness (culling), and
//    which material colour of each face tracks the vertex colour (colorMaterialApplies, as
//    the oracle enables colour material per mesh);
//  * the scene state: lighting, light-model ambient, local viewer, two-sided lighting, the
//    specular model, GL_NORMALIZE, fog with its mode, distance and parameters (depth cue
//    included), the background.
//
// What this does not do: draw anything, decide facing, or judge whether GL could draw the
// scene (more than 8 lights, shininess above 128, the Phong specular model and depth cue are
// written as they are; the page draws them as their definitions in docs/SCENE_FORMAT.md say).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "src/core/scene/scene.h"

namespace shadelab::webgl {

// Format identifier and version of the JSON below (the page refuses anything else).
inline constexpr const char* kDrawListFormat = "shadelab-webgl-drawlist";
inline constexpr int kDrawListVersion = 1;

// The draw list of `scene` for an image of `viewport`. `source` names the scene in the JSON.
// Float arrays are base64 of little-endian float32, index arrays of uint32.
nlohmann::json drawList(const Scene& scene, const Viewport& viewport, const std::string& source);

}  // namespace shadelab::webgl
