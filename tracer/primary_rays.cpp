// Ray generation (primary_rays.h).
#include "tracer/primary_rays.h"

#include <limits>

namespace shadelab::tracer {

void makePrimaryRay(const Camera& camera, const EyeRayGenerator& eyeRay, double xw, double yw, unsigned id,
                    RTCRayHit* rh, RayRecord* rec) {
  const EyeRay eye = eyeRay(xw, yw);
  *rec = RayRecord{};
  rec->eye = {eye.origin, eye.direction};
  // direction.z = -1: t is the eye-plane depth, so GL's near and far planes are t bounds.
  rec->tMin = camera.znear;
  rec->tMax = camera.zfar;
  RTCRay& r = rh->ray;
  r.org_x = float(eye.origin.x);
  r.org_y = float(eye.origin.y);
  r.org_z = float(eye.origin.z);
  r.dir_x = float(eye.direction.x);
  r.dir_y = float(eye.direction.y);
  r.dir_z = float(eye.direction.z);
  // A little wider than [znear, zfar] in float: the filters and exact intersectors decide the
  // bounds in double.
  r.tnear = float(camera.znear * (1.0 - 1e-6));
  r.tfar = camera.hasFarPlane() ? float(camera.zfar * (1.0 + 1e-6)) : std::numeric_limits<float>::infinity();
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = id;
  r.flags = 0;
  rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

void makeRowRays(const Camera& camera, const EyeRayGenerator& eyeRay, const std::vector<glm::dvec2>& pattern,
                 int x0, int pixels, int glRow, RTCRayHit* rays, RayRecord* records) {
  const int spp = int(pattern.size());
  for (int px = 0; px < pixels; ++px)
    for (int s = 0; s < spp; ++s) {
      const unsigned id = unsigned(px * spp + s);
      makePrimaryRay(camera, eyeRay, x0 + px + pattern[s].x, glRow + pattern[s].y, id, &rays[id],
                     &records[id]);
    }
}

}  // namespace shadelab::tracer
