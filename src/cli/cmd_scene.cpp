// shadelab scene KIND: writes one of the procedural test scenes (generate/scenes.h) as a
// self-contained glTF 2.0 file. Parses, calls the library, writes atomically, prints a line.
#include <cstdio>
#include <functional>
#include <memory>

#include "src/cli/commands.h"
#include "src/analysis/generate/options.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

using generate::CommonArgs;

struct SceneArgs {
  std::string output;
  CommonArgs common;
  generate::SphereOptions sphere;
  generate::GridOptions grid;
  std::string gridCells, gridSize, gridNormal, gridRotate;
  generate::PolygonOptions polygon;
  std::string polygonVertices, polygonValues;
  generate::TVertexOptions tvertex;
  double tValue = 0.0;
  CLI::Option* tValueOption = nullptr;
  generate::StripOptions strip;
  generate::RecedingOptions receding;
  std::string recedingCells, recedingSize, recedingPattern = "stripes", recedingValues;
};

void addCommonOptions(CLI::App* cmd, SceneArgs& a) {
  CommonArgs& c = a.common;
  cmd->add_option("-o,--output", a.output, "Output file (.gltf, buffers embedded)")->required();

  auto* camera = cmd->add_option_group("Camera", "Default: on +Z of the object, framing it");
  camera->add_option("--camera-pos", c.cameraPos, "Eye position x,y,z (world)");
  camera->add_option("--look-at", c.lookAt, "Point looked at x,y,z (default: the object's centre)");
  camera->add_option("--up", c.up, "Up hint x,y,z (default 0,1,0)");
  camera->add_option("--yfov", c.yfov, "Vertical field of view in degrees (default 45)");
  camera->add_option("--znear", c.znear, "Near plane distance (default: from the framing)");
  camera->add_option("--zfar", c.zfar, "Far plane distance (perspective default: none, infinite)");
  camera->add_option("--ortho", c.ortho, "Orthographic camera with half extents xmag,ymag");

  auto* lights = cmd->add_option_group("Lights", "Default: one directional light (tvertex: a point light)");
  lights
      ->add_option("--light", c.lights,
                   "Repeatable: directional:DX,DY,DZ (the way the light travels) | point:X,Y,Z | "
                   "spot:X,Y,Z:DX,DY,DZ:CUTOFF_DEG:EXPONENT | none")
      ->allow_extra_args(false);
  lights->add_option("--light-attenuation", c.lightAttenuation,
                     "k0,k1,k2 for every light (default 1,0,0; GL applies it to point and spot lights)");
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
  state->add_flag("--no-normalize", c.noNormalize, "Do not renormalize transformed normals");
  state->add_option("--provoking", c.provoking, "Flat-shading vertex of triangles: last (default) | first");
  state->add_option("--background", c.background, "Clear colour r,g,b (default 0,0,0)");
  state->add_option("--global-ambient", c.globalAmbient,
                    "GL_LIGHT_MODEL_AMBIENT r,g,b[,a] (default 0.2,0.2,0.2)");
}

// Counts for the confirmation line.
std::string describe(const nlohmann::json& gltf) {
  const auto& primitive = gltf["meshes"][0]["primitives"][0];
  const std::size_t vertices = gltf["accessors"][primitive["attributes"]["POSITION"].get<int>()]["count"];
  const std::size_t indices = gltf["accessors"][primitive["indices"].get<int>()]["count"];
  const std::size_t lights = gltf.contains("extensions") && gltf["extensions"].contains("KHR_lights_punctual")
                                 ? gltf["extensions"]["KHR_lights_punctual"]["lights"].size()
                                 : 0;
  return std::to_string(vertices) + " vertices, " + std::to_string(indices / 3) + " triangles, " +
         std::to_string(lights) + (lights == 1 ? " light" : " lights");
}

void addKind(CLI::App* scene, SceneArgs& a, CommandResult& result, const std::string& kind,
             const std::string& description, const std::function<void(CLI::App*)>& addOptions,
             const std::function<nlohmann::json(const generate::CommonOptions&)>& make) {
  CLI::App* cmd = scene->add_subcommand(kind, description);
  addOptions(cmd);
  addCommonOptions(cmd, a);
  cmd->callback([&a, &result, kind, make] {
    const std::string& path = a.output;
    if (path.size() < 5 || path.substr(path.size() - 5) != ".gltf")
      throw InputError("", "--output",
                       "'" + path + "': the scene is written as glTF JSON; name it FILE.gltf");
    const nlohmann::json gltf = make(generate::commonOptionsFrom(a.common));
    stopAfterValidation();
    writeTextFileAtomically(path, gltf.dump(1) + "\n");
    std::printf("shadelab scene %s: wrote %s (%s)\n", kind.c_str(), path.c_str(), describe(gltf).c_str());
    result.exitCode = int(ExitCode::Ok);
  });
}

}  // namespace

void addSceneCommand(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<SceneArgs>();
  SceneArgs& a = *args;
  CLI::App* scene = app.add_subcommand(
      "scene", "Write a procedural test scene (glTF 2.0 + SHADELAB_fixed_function) to a .gltf file");
  scene->require_subcommand(1);
  scene->footer("Run `shadelab scene KIND --help` for the options of a kind.");
  // The subcommand's callbacks run after the app has parsed; keep the arguments alive with it.
  scene->callback([args] {});

  addKind(
      scene, a, result, "sphere",
      "A UV sphere with smooth vertex normals; declares the exact sphere as its surface",
      [&a](CLI::App* c) {
        c->add_option("--segments", a.sphere.segments, "Divisions around the Y axis (>= 3)")
            ->capture_default_str();
        c->add_option("--rings", a.sphere.rings, "Divisions pole to pole (>= 2)")->capture_default_str();
        c->add_option("--radius", a.sphere.radius, "Radius")->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) { return generate::makeSphereScene(a.sphere, c); });

  addKind(
      scene, a, result, "grid", "A tessellated plane; every vertex normal is the plane normal",
      [&a](CLI::App* c) {
        c->add_option("--cells", a.gridCells, "Cells NxM (default 8x8)");
        c->add_option("--size", a.gridSize, "Side S, or SX,SY (default 2)");
        c->add_option("--normal", a.gridNormal, "Plane normal x,y,z (default 0,0,1, facing the camera)");
        c->add_option("--rotate", a.gridRotate, "Then rotate RX,RY,RZ degrees about X, Y, Z");
      },
      [&a](const generate::CommonOptions& c) {
        generate::GridOptions o = a.grid;
        if (!a.gridCells.empty()) {
          const glm::ivec2 cells = generate::parseCells(a.gridCells, "--cells");
          o.cellsU = cells.x;
          o.cellsV = cells.y;
        }
        if (!a.gridSize.empty()) {
          const auto s = generate::parseNumberList(a.gridSize, "--size");
          if (s.size() > 2)
            throw InputError("", "--size", "'" + a.gridSize + "': write S or SX,SY, e.g. 2 or 4,2");
          o.size = s.size() == 1 ? glm::dvec2(s[0]) : glm::dvec2(s[0], s[1]);
        }
        if (!a.gridNormal.empty()) o.normal = generate::parseVec3(a.gridNormal, "--normal", "0,0,1");
        if (!a.gridRotate.empty()) o.rotateDegrees = generate::parseVec3(a.gridRotate, "--rotate", "30,0,0");
        return generate::makeGridScene(o, c);
      });

  addKind(
      scene, a, result, "polygon",
      "A convex polygon in z = 0 (polygons extension + fan triangles), optional vertex values",
      [&a](CLI::App* c) {
        c->add_option("--sides", a.polygon.sides, "Sides of a regular polygon (>= 3)")->capture_default_str();
        c->add_option("--radius", a.polygon.radius, "Circumradius of the regular polygon")
            ->capture_default_str();
        c->add_option("--vertices", a.polygonVertices,
                      "Explicit convex counter-clockwise vertices \"x,y;x,y;...\" (instead of --sides)");
        c->add_option("--values", a.polygonValues,
                      "Grey COLOR_0 value per vertex a,b,c,... in [0, 1], e.g. 1,0,1,0");
        c->add_option("--rotate", a.polygon.rotateDegrees, "Rotate by degrees about +Z (the view axis)")
            ->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) {
        generate::PolygonOptions o = a.polygon;
        if (!a.polygonVertices.empty()) o.vertices = generate::parseVertices(a.polygonVertices, "--vertices");
        if (!a.polygonValues.empty()) o.values = generate::parseNumberList(a.polygonValues, "--values");
        return generate::makePolygonScene(o, c);
      });

  addKind(
      scene, a, result, "tvertex", "One large quad above two small quads: a T-junction on the shared edge",
      [&a](CLI::App* c) {
        c->add_option("--size", a.tvertex.size, "Side of the square patch")->capture_default_str();
        c->add_option("--t-position", a.tvertex.tPosition,
                      "Where the T vertex lies along the shared edge, in (0, 1)")
            ->capture_default_str();
        a.tValueOption = c->add_option("--t-value", a.tValue,
                                       "Grey COLOR_0 at the T vertex in [0, 1] (default: no colours)");
        c->add_option("--base-value", a.tvertex.baseValue,
                      "Grey COLOR_0 at the other vertices (with --t-value)")
            ->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) {
        generate::TVertexOptions o = a.tvertex;
        if (a.tValueOption->count() > 0) o.tValue = a.tValue;
        return generate::makeTVertexScene(o, c);
      });

  addKind(
      scene, a, result, "strip",
      "A corrugated strip of flat quads whose vertex normals are all +Z (exact facets declared)",
      [&a](CLI::App* c) {
        c->add_option("--quads", a.strip.quads, "Facets along X")->capture_default_str();
        c->add_option("--quad-size", a.strip.quadSize, "Width of a facet along X and height of the strip")
            ->capture_default_str();
        c->add_option("--depth", a.strip.depth, "Height of the ridges along +Z")->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) { return generate::makeStripScene(a.strip, c); });

  addKind(
      scene, a, result, "receding",
      "A long floor seen at a grazing angle, with checker or stripe vertex values",
      [&a](CLI::App* c) {
        c->add_option("--cells", a.recedingCells, "Cells ACROSSxALONG (default 4x40)");
        c->add_option("--size", a.recedingSize, "WIDTH,LENGTH (default 4,40)");
        c->add_option("--pattern", a.recedingPattern, "none | checker | stripes (rows alternate)")
            ->capture_default_str();
        c->add_option("--pattern-values", a.recedingValues, "Grey values LO,HI in [0, 1] (default 0,1)");
      },
      [&a](const generate::CommonOptions& c) {
        generate::RecedingOptions o = a.receding;
        if (!a.recedingCells.empty()) {
          const glm::ivec2 cells = generate::parseCells(a.recedingCells, "--cells");
          o.cellsAcross = cells.x;
          o.cellsAlong = cells.y;
        }
        if (!a.recedingSize.empty()) {
          const glm::dvec2 s = generate::parseVec2(a.recedingSize, "--size", "4,40 (width,length)");
          o.width = s.x;
          o.length = s.y;
        }
        o.pattern = generate::parsePattern(a.recedingPattern, "--pattern");
        if (!a.recedingValues.empty())
          o.patternValues = generate::parseVec2(a.recedingValues, "--pattern-values", "0,1");
        return generate::makeRecedingScene(o, c);
      });
}

}  // namespace shadelab::cli
