// shadelab scene KIND: writes one of the procedural test scenes (generate/scenes.h) as a
// self-contained glTF 2.0 file (.gltf) or a binary glTF (.glb). Parses, calls the library,
// writes atomically, prints a line. The common options and the write step are scene_options.h.
#include <functional>
#include <memory>

#include "src/analysis/generate/options.h"
#include "src/analysis/generate/scenes.h"
#include "src/cli/commands.h"
#include "src/cli/scene_options.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct SceneArgs {
  SceneCommonFlags flags;
  generate::SphereOptions sphere;
  generate::GridOptions grid;
  std::string gridCells, gridSize, gridNormal;
  generate::PolygonOptions polygon;
  std::string polygonVertices, polygonValues;
  generate::TVertexOptions tvertex;
  double tValue = 0.0;
  CLI::Option* tValueOption = nullptr;
  generate::StripOptions strip;
  generate::RecedingOptions receding;
  std::string recedingCells, recedingSize, recedingPattern = "stripes", recedingValues;
  generate::CylinderOptions cylinder;
  generate::TorusOptions torus;
  generate::BilinearOptions bilinear;
  std::string bilinearCorners, bilinearCells;
  generate::SubdivisionOptions subdivision;
};

void addKind(CLI::App* scene, SceneArgs& a, CommandResult& result, const std::string& kind,
             const std::string& description, const std::function<void(CLI::App*)>& addOptions,
             const std::function<nlohmann::json(const generate::CommonOptions&)>& make) {
  CLI::App* cmd = scene->add_subcommand(kind, description);
  addOptions(cmd);
  addSceneCommonOptions(cmd, a.flags);
  cmd->callback([&a, &result, kind, make] {
    checkSceneOutputPath(a.flags.output);
    const nlohmann::json gltf = make(generate::commonOptionsFrom(a.flags.common));
    stopAfterValidation();
    writeSceneFile(kind, a.flags.output, gltf);
    result.exitCode = int(ExitCode::Ok);
  });
}

}  // namespace

void addSceneCommand(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<SceneArgs>();
  SceneArgs& a = *args;
  CLI::App* scene = app.add_subcommand(
      "scene", "Write a procedural test scene (glTF 2.0 + SHADELAB_fixed_function) to a .gltf or .glb file");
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
        c->add_option("--normal", a.gridNormal,
                      "Plane normal x,y,z in the object's frame (default 0,0,1, facing the camera)");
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

  addKind(
      scene, a, result, "cylinder",
      "An open cylinder (no caps) around +Y with radial vertex normals; declares the exact cylinder",
      [&a](CLI::App* c) {
        c->add_option("--radius", a.cylinder.radius, "Radius (world units before --scale)")
            ->capture_default_str();
        c->add_option("--height", a.cylinder.height, "Height along +Y, centred on the origin")
            ->capture_default_str();
        c->add_option("--segments", a.cylinder.segments, "Divisions around the axis (>= 3)")
            ->capture_default_str();
        c->add_option("--rings", a.cylinder.rings, "Bands along the axis (>= 1)")->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) { return generate::makeCylinderScene(a.cylinder, c); });

  addKind(
      scene, a, result, "torus",
      "A ring torus around +Z (facing the default camera) with exact vertex normals; declares the exact "
      "torus",
      [&a](CLI::App* c) {
        c->add_option("--major", a.torus.major, "Radius of the centre circle")->capture_default_str();
        c->add_option("--minor", a.torus.minor, "Radius of the tube (< --major)")->capture_default_str();
        c->add_option("--segments", a.torus.segments, "Divisions around the axis (>= 3)")
            ->capture_default_str();
        c->add_option("--rings", a.torus.rings, "Divisions around the tube (>= 3)")->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) { return generate::makeTorusScene(a.torus, c); });

  addKind(
      scene, a, result, "bilinear",
      "A bilinear patch through four corners (default: a twisted saddle), meshed as quads of triangle "
      "pairs with the patch's normals; declares the exact bilinear surface",
      [&a](CLI::App* c) {
        c->add_option("--corners", a.bilinearCorners,
                      "Corners \"x,y,z;x,y,z;x,y,z;x,y,z\" in counter-clockwise order seen from the front "
                      "(P(0,0), P(1,0), P(1,1), P(0,1); default \"-1,-1,-0.5;1,-1,0.5;1,1,-0.5;-1,1,0.5\")");
        c->add_option("--cells", a.bilinearCells,
                      "Quads NxM along u and v (default 8x8); each is exactly a piece of the patch");
      },
      [&a](const generate::CommonOptions& c) {
        generate::BilinearOptions o = a.bilinear;
        if (!a.bilinearCorners.empty()) generate::parseCorners(a.bilinearCorners, "--corners", o.corners);
        if (!a.bilinearCells.empty()) {
          const glm::ivec2 cells = generate::parseCells(a.bilinearCells, "--cells");
          o.cellsU = cells.x;
          o.cellsV = cells.y;
        }
        return generate::makeBilinearScene(o, c);
      });

  addKind(
      scene, a, result, "subdivision",
      "A Catmull-Clark control cage (a cube, its faces 4-vertex polygons); the mesh is the cage, vertex "
      "normals the averaged face normals (the limit normals for a cube); declares the subdivision surface",
      [&a](CLI::App* c) {
        c->add_option("--size", a.subdivision.size, "Edge length of the cube cage, centred on the origin")
            ->capture_default_str();
      },
      [&a](const generate::CommonOptions& c) { return generate::makeSubdivisionScene(a.subdivision, c); });

  addSceneWrapCommand(scene, result);
}

}  // namespace shadelab::cli
