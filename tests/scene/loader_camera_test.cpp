// Cameras: glTF perspective (with and without zfar) and orthographic, the framing default
// camera, selection by node name, the aspect-ratio warning, and eye space from the camera node.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/scene/loader_test_util.h"

namespace shadelab {
namespace {

using namespace test;

GltfBuilder withTriangle() {
  GltfBuilder b;
  b.addNode({{"name", "tri"}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
  return b;
}

TEST(scene_camera, PerspectiveWithAndWithoutFarPlane) {
  GltfBuilder b = withTriangle();
  const int finite =
      b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.25}, {"zfar", 50}}}});
  const int infinite =
      b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.5}}}});
  b.addNode({{"name", "near"}, {"camera", finite}, {"translation", {0, 0, 5}}});
  b.addNode({{"name", "far"}, {"camera", infinite}, {"translation", {0, 0, 5}}});
  const Scene s = load(b, "cam_persp.gltf");
  EXPECT_EQ(s.camera.name, "near");  // the first depth-first
  EXPECT_EQ(s.camera.projection, Camera::Projection::Perspective);
  EXPECT_DOUBLE_EQ(s.camera.yfovRadians, 0.5);
  EXPECT_DOUBLE_EQ(s.camera.znear, 0.25);
  EXPECT_DOUBLE_EQ(s.camera.zfar, 50);
  EXPECT_TRUE(s.camera.hasFarPlane());
  EXPECT_EQ(s.camera.aspectRatio, 0.0);
  EXPECT_FALSE(s.camera.isDefault);
  LoadOptions o;
  o.cameraName = "far";
  const Scene f = load(b, "cam_persp.gltf", o);
  EXPECT_EQ(f.camera.name, "far");
  EXPECT_DOUBLE_EQ(f.camera.yfovRadians, 0.7);
  EXPECT_FALSE(f.camera.hasFarPlane());
  EXPECT_TRUE(std::isinf(f.camera.zfar));
}

TEST(scene_camera, OrthographicKeepsMagnifications) {
  GltfBuilder b = withTriangle();
  const int c = b.addCamera(
      {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1.5}, {"znear", 0}, {"zfar", 20}}}});
  b.addNode({{"name", "ortho"}, {"camera", c}, {"translation", {0, 0, 5}}});
  const Scene s = load(b, "cam_ortho.gltf");
  EXPECT_EQ(s.camera.projection, Camera::Projection::Orthographic);
  EXPECT_DOUBLE_EQ(s.camera.xmag, 2);
  EXPECT_DOUBLE_EQ(s.camera.ymag, 1.5);
  EXPECT_DOUBLE_EQ(s.camera.znear, 0);
  EXPECT_DOUBLE_EQ(s.camera.zfar, 20);
}

TEST(scene_camera, EyeSpaceIsTheCameraNodesInverseWorldTransform) {
  GltfBuilder b = withTriangle();
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  // The camera sits at (10, 0, 0) turned +90 degrees about Y: it looks down world -X.
  const double h = std::sqrt(0.5);
  const int cam = b.addNode({{"name", "cam"}, {"camera", c}}, false);
  b.addNode({{"name", "rig"}, {"translation", {10, 0, 0}}, {"rotation", {0, h, 0, h}}, {"children", {cam}}});
  const Scene s = load(b, "cam_frame.gltf");
  // World (1, 0, 0) lies 9 units in front of the camera.
  expectNear(s.meshes[0].positionsEye[1], {0, 0, -9}, 1e-9);
  expectNear(s.meshes[0].positionsEye[2], {0, 1, -10}, 1e-9);
  expectNear(glm::dvec3(s.camera.worldFromEye[3]), {10, 0, 0});
  expectNear(glm::dvec3(s.camera.worldFromEye[2]), {1, 0, 0}, 1e-12);
  EXPECT_FALSE(hasWarning(s, "scale"));
}

TEST(scene_camera, ScaledCameraNodeUsesRigidPartAndWarns) {
  GltfBuilder b = withTriangle();
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  b.addNode({{"name", "cam"}, {"camera", c}, {"translation", {0, 0, 4}}, {"scale", {3, 3, 3}}});
  const Scene s = load(b, "cam_scaled.gltf");
  expectNear(s.meshes[0].positionsEye[1], {1, 0, -4});
  EXPECT_TRUE(hasWarning(s, "camera node 'cam' (nodes[1]) has scale"));
}

TEST(scene_camera, UnknownCameraNameListsTheCameraNodes) {
  GltfBuilder b = withTriangle();
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  b.addNode({{"name", "left"}, {"camera", c}});
  b.addNode({{"name", "right"}, {"camera", c}});
  LoadOptions o;
  o.cameraName = "centre";
  const InputError e = loadError(b, "cam_names.gltf", o);
  const std::string msg = e.what();
  EXPECT_NE(msg.find("'centre'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'left', 'right'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cam_names.gltf"), std::string::npos) << msg;
  o.cameraName = "right";
  EXPECT_EQ(load(b, "cam_names.gltf", o).camera.name, "right");
  // A name with no camera in the file at all is refused too (not replaced by the default).
  GltfBuilder none = withTriangle();
  const InputError e2 = loadError(none, "cam_none.gltf", o);
  EXPECT_NE(std::string(e2.what()).find("no camera nodes"), std::string::npos);
}

TEST(scene_camera, AspectRatioDifferentFromTheImageWarns) {
  GltfBuilder b = withTriangle();
  const int c = b.addCamera(
      {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"aspectRatio", 2.0}}}});
  b.addNode({{"name", "cam"}, {"camera", c}, {"translation", {0, 0, 3}}});
  LoadOptions o;
  o.viewport = {512, 512};
  const Scene s = load(b, "cam_aspect.gltf", o);
  EXPECT_DOUBLE_EQ(s.camera.aspectRatio, 2.0);
  EXPECT_DOUBLE_EQ(s.camera.effectiveAspect(o.viewport), 2.0);
  EXPECT_TRUE(hasWarning(s, "aspectRatio 2 differs"));
  o.viewport = {800, 400};
  EXPECT_FALSE(hasWarning(load(b, "cam_aspect.gltf", o), "aspectRatio"));
}

TEST(scene_camera, DefaultCameraFramesTheBoundingBoxFromPlusZ) {
  for (Viewport vp : {Viewport{512, 512}, Viewport{300, 600}, Viewport{900, 300}}) {
    GltfBuilder b;
    const int pos = b.addVec3({-3, 1, 2, 5, 1, 2, 5, 4, -6, -3, 4, -6});
    const int ind = b.addIndices({0, 1, 2, 0, 2, 3});
    b.addNode({{"translation", {1, 1, 1}},
               {"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", ind}}}))}});
    LoadOptions o;
    o.viewport = vp;
    const Scene s = load(b, "cam_default.gltf", o);
    const Camera& c = s.camera;
    EXPECT_TRUE(c.isDefault);
    EXPECT_EQ(c.name, "default");
    EXPECT_NEAR(c.yfovRadians, glm::radians(45.0), 1e-12);
    EXPECT_TRUE(hasWarning(s, "default perspective camera (yfov 45 degrees)"));
    // On +Z of the world box centre (2, 3.5, -1), looking down -Z.
    const glm::dvec3 eye(c.worldFromEye[3]);
    EXPECT_NEAR(eye.x, 2.0, 1e-12);
    EXPECT_NEAR(eye.y, 3.5, 1e-12);
    EXPECT_GT(eye.z, 3.0);
    expectNear(glm::dvec3(c.worldFromEye[2]), {0, 0, 1});
    // Every vertex projects inside the image and in front of the near plane.
    for (const glm::dvec3& p : s.meshes[0].positionsEye) {
      EXPECT_LT(p.z, -c.znear);
      const glm::dvec3 w = windowFromEye(c, vp, p);
      EXPECT_GE(w.x, 0.0);
      EXPECT_LE(w.x, vp.width);
      EXPECT_GE(w.y, 0.0);
      EXPECT_LE(w.y, vp.height);
    }
  }
}

}  // namespace
}  // namespace shadelab
