#include "src/cli/scene_options.h"

#include <cstdio>
#include <fstream>

#include "src/analysis/generate/gltf_writer.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Counts for the confirmation line.
std::string describe(const nlohmann::json& gltf) {
  const auto& primitive = gltf["meshes"][0]["primitives"][0];
  const std::size_t vertices = gltf["accessors"][primitive["attributes"]["POSITION"].get<int>()]["count"];
  const std::size_t elements =
      primitive.contains("indices")
          ? gltf["accessors"][primitive["indices"].get<int>()]["count"].get<std::size_t>()
          : vertices;
  std::size_t lights = gltf.contains("extensions") && gltf["extensions"].contains("KHR_lights_punctual")
                           ? gltf["extensions"]["KHR_lights_punctual"]["lights"].size()
                           : 0;
  for (const auto& node : gltf["nodes"])
    if (node.contains("extensions") && node["extensions"].contains(generate::kFixedFunctionExtension) &&
        node["extensions"][generate::kFixedFunctionExtension].contains("areaLight"))
      ++lights;
  return std::to_string(vertices) + " vertices, " + std::to_string(elements / 3) + " triangles, " +
         std::to_string(lights) + (lights == 1 ? " light" : " lights");
}

}  // namespace

void addSceneCommonOptions(CLI::App* cmd, SceneCommonFlags& flags, const std::string& defaultLightNote) {
  generate::CommonArgs& c = flags.common;
  cmd->add_option("-o,--output", flags.output,
                  "Output file: FILE.gltf (JSON, buffer embedded as a data URI) or FILE.glb (binary glTF)")
      ->required();

  auto* object = cmd->add_option_group(
      "Object transform",
      "The object node's glTF translation, rotation and scale (local = T * R * S); the default camera "
      "frames the transformed object");
  object->add_option("--translate", c.translate, "Translation X,Y,Z in world units (default 0,0,0)");
  object->add_option("--rotate", c.rotate,
                     "Rotation in degrees: DEG about +Z (the view axis), or X,Y,Z about the world X, "
                     "then Y, then Z axes (default 0)");
  object->add_option("--scale", c.scale,
                     "Scale S (uniform) or SX,SY,SZ along the object's local axes; non-zero, negative "
                     "mirrors (default 1)");

  auto* camera = cmd->add_option_group(
      "Camera", "Default: on world +Z of the (transformed) object, framing its bounding sphere");
  camera->add_option("--camera-pos", c.cameraPos, "Eye position x,y,z (world)");
  camera->add_option("--look-at", c.lookAt, "Point looked at x,y,z (default: the object's centre)");
  camera->add_option("--up", c.up, "Up hint x,y,z (default 0,1,0)");
  camera->add_option("--yfov", c.yfov, "Vertical field of view in degrees (default 45)");
  camera->add_option("--znear", c.znear, "Near plane distance (default: from the framing)");
  camera->add_option("--zfar", c.zfar, "Far plane distance (perspective default: none, infinite)");
  camera->add_option("--ortho", c.ortho, "Orthographic camera with half extents xmag,ymag");

  auto* lights = cmd->add_option_group(
      "Lights", "Default: " + defaultLightNote + "; none when only --area-light is given");
  lights
      ->add_option("--light", c.lights,
                   "Repeatable: directional:DX,DY,DZ (the way the light travels) | point:X,Y,Z | "
                   "spot:X,Y,Z:DX,DY,DZ:CUTOFF_DEG:EXPONENT | none (world coordinates)")
      ->allow_extra_args(false);
  lights
      ->add_option(
          "--area-light", c.areaLights,
          "Repeatable: a rectangle light X,Y,Z:W,H[:M,N] (docs/SCENE_FORMAT.md section 4.1) centred at X,Y,Z "
          "(world), W x H in its local XY plane, its -Z (emitting side) facing the object's centre; "
          "emulated by M x N point lights in the rasterizer (default 2,2: GL guarantees 8 lights); colours "
          "and attenuation "
          "from --light-*")
      ->allow_extra_args(false);
  lights->add_option(
      "--light-attenuation", c.lightAttenuation,
      "k0,k1,k2 for every light (default 1,0,0; GL applies it to point, spot and area lights)");
  lights->add_option("--light-ambient", c.lightAmbient, "r,g,b[,a] of every light (default 0,0,0)");
  lights->add_option("--light-diffuse", c.lightDiffuse, "r,g,b[,a] of every light (default 1,1,1)");
  lights->add_option("--light-specular", c.lightSpecular, "r,g,b[,a] of every light (default 1,1,1)");

  auto* material = cmd->add_option_group("Material", "Default: grey diffuse, white specular, shininess 32");
  material->add_option("--diffuse", c.diffuse, "r,g,b[,a] (default 0.8,0.8,0.8)");
  material->add_option("--ambient", c.ambient, "r,g,b[,a] (default 0.2,0.2,0.2)");
  material->add_option("--specular", c.specular, "r,g,b[,a] (default 1,1,1)");
  material->add_option("--emission", c.emission, "r,g,b[,a] (default 0,0,0)");
  material->add_option("--shininess", c.shininess, "Specular exponent in [0, 1e6] (default 32)");
  material->add_flag("--double-sided", c.doubleSided, "Draw back faces (glTF doubleSided)");
  material->add_option("--back-diffuse", c.backDiffuse,
                       "Diffuse r,g,b[,a] of back faces (seen with --double-sided --two-side)");

  auto* state =
      cmd->add_option_group("Scene state", "The fixed-function state (docs/SCENE_FORMAT.md section 5)");
  state->add_flag("--no-lighting", c.noLighting, "Lighting off: vertex colour or diffuse as is");
  state->add_flag("--local-viewer", c.localViewer, "GL_LIGHT_MODEL_LOCAL_VIEWER");
  state->add_flag("--two-side", c.twoSide, "GL_LIGHT_MODEL_TWO_SIDE");
  state->add_option("--specular-model", c.specularModel, "blinn (GL, default) | phong");
  state->add_option("--fog", c.fog,
                    "linear:START:END | exp:DENSITY | exp2:DENSITY | depthcue:NEAR:FAR:NEARSCALE:FARSCALE");
  state->add_option("--fog-color", c.fogColor, "r,g,b (default 0,0,0)");
  state->add_option("--fog-distance", c.fogDistance, "eye_plane (default) | radial");
  state->add_option("--color-material", c.colorMaterial,
                    "none | ambient | diffuse | specular | emission | ambient_and_diffuse (default: "
                    "ambient_and_diffuse when the geometry has vertex colours and lighting is on)");
  state->add_option("--color-material-face", c.colorMaterialFace, "front | back | front_and_back (default)");
  state->add_flag(
      "--no-normalize", c.noNormalize,
      "Do not renormalize transformed normals (GL_NORMALIZE off: a --scale changes the lighting)");
  state->add_option("--provoking", c.provoking, "Flat-shading vertex of triangles: last (default) | first");
  state->add_option("--background", c.background, "Clear colour r,g,b (default 0,0,0)");
  state->add_option("--global-ambient", c.globalAmbient,
                    "GL_LIGHT_MODEL_AMBIENT r,g,b[,a] (default 0.2,0.2,0.2)");
}

void checkSceneOutputPath(const std::string& path) {
  if (!endsWith(path, ".gltf") && !endsWith(path, ".glb"))
    throw InputError(
        "", "--output",
        "'" + path + "': the scene is written as glTF; name it FILE.gltf (JSON text) or FILE.glb (binary)");
}

void writeSceneFile(const std::string& command, const std::string& path, const nlohmann::json& gltf) {
  checkSceneOutputPath(path);
  if (endsWith(path, ".glb")) {
    const generate::GltfParts parts = generate::splitEmbeddedBuffer(gltf);
    const std::vector<std::uint8_t> bytes = generate::encodeGlb(parts.json, parts.buffer);
    writeFileAtomically(path, [&bytes](const std::string& temporaryPath) {
      std::ofstream out(temporaryPath, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
      out.close();
      if (!out) throw InputError(temporaryPath, "", "cannot write the file (disk full or not writable?)");
    });
  } else {
    writeTextFileAtomically(path, gltf.dump(1) + "\n");
  }
  std::printf("shadelab scene %s: wrote %s (%s)\n", command.c_str(), path.c_str(), describe(gltf).c_str());
}

}  // namespace shadelab::cli
