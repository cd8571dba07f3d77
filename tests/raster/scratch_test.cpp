#include <gtest/gtest.h>
#include "image/image_io.h"
#include "test_scenes.h"
namespace shadelab::raster {
using namespace testing;
TEST(raster_Scratch, Dump) {
  Scene s = emptyScene();
  Light l; l.positionEye = {2, 2, 0, 1}; l.specular = {1,1,1,1};
  s.lights.push_back(l);
  s.meshes.push_back(sphere({0, 0, -4}, 1.2, 8, 12));
  Material m; m.front.specular = {0.8,0.8,0.8,1}; m.front.shininess = 40; s.materials.push_back(m);
  s.meshes[0].material = 0;
  Mesh q = quad(0.8, -0.5, 1.0, 0.6, -3.5); q.colors = {{1,0,0,1},{0,1,0,1},{0,0,1,1},{1,1,0,1}}; q.vertexColorDrivesMaterial = true;
  s.meshes.push_back(q);
  updateFeatureMask(s);
  for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    RasterOptions o = options(256, 192, sh); o.spp = 4;
    RenderOutput out = render(s, o);
    writeImage("/tmp/raster_" + std::to_string(int(sh)) + ".png", out.color);
  }
}
}
