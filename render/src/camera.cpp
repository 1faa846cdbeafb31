#include "camera.h"

#include <vtkCamera.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace oristudio::render::detail {

using Vec3 = Eigen::Vector3d;

CameraFit camera_fit(std::vector<double> b, const SnapshotOptions& o, const std::string& what) {
  if (b.empty()) b = {-1, 1, -1, 1, 0, 0};
  for (int k = 0; k < 3; ++k)
    if (!(b[2 * k] <= b[2 * k + 1])) b[2 * k] = b[2 * k + 1] = 0;
  const Vec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const Vec3 ext = hi - lo;
  CameraFit fit;
  fit.center = (lo + hi) / 2;
  fit.size = std::max(ext.maxCoeff(), 1e-12);

  const std::string& v = o.view;
  const double deg = M_PI / 180;
  if (v == "2d" || v == "top" || v == "xy" || (v == "auto" && ext.z() <= 1e-9 * fit.size)) {
    fit.planar = true;
    fit.toward_eye = Vec3::UnitZ();
    fit.up = Vec3::UnitY();
  } else if (v == "3d" || v == "iso" || v == "auto") {
    fit.toward_eye = Vec3(1.0, -1.3, 1.1);  // looking down at the folded sheet from the front-right
  } else if (v == "front") {
    fit.toward_eye = -Vec3::UnitY();
  } else if (v == "angles") {
    const double az = o.azimuth * deg, el = o.elevation * deg;
    fit.toward_eye = Vec3(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  } else {
    throw std::runtime_error(what + ": unknown view '" + v + "' (expected auto, top, front, iso or angles)");
  }
  fit.toward_eye.normalize();
  if (!fit.planar) {
    // z up on the screen, unless looking (almost) straight down, where +y is up.
    const Vec3 up0 = std::abs(fit.toward_eye.z()) > 0.999 ? Vec3::UnitY() : Vec3::UnitZ();
    const Vec3 right = up0.cross(fit.toward_eye).normalized();
    fit.up = fit.toward_eye.cross(right).normalized();
  }
  const Vec3 right = fit.up.cross(fit.toward_eye).normalized();
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    const Vec3 d = corner - fit.center;
    fit.half_w = std::max(fit.half_w, std::abs(d.dot(right)));
    fit.half_h = std::max(fit.half_h, std::abs(d.dot(fit.up)));
  }
  return fit;
}

void place_camera(vtkCamera* cam, const CameraFit& fit, double aspect, double title_band, double right_band) {
  const double margin = 1.12;
  // Visible half height S: the structure's half height fits in S (1 - title_band) and its half
  // width in S aspect (1 - right_band); the focal point moves up and right so that the bands
  // stay free.
  double S = std::max(fit.half_h * margin / (1 - title_band), fit.half_w * margin / (aspect * (1 - right_band)));
  if (!(S > 0)) S = 1;
  const Vec3 right = fit.up.cross(fit.toward_eye).normalized();
  const Vec3 focal = fit.center + fit.up * (title_band * S) + right * (right_band * S * aspect);
  const Vec3 eye = focal + fit.toward_eye * (4 * fit.size + 1);
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(focal.data());
  cam->SetPosition(eye.data());
  cam->SetViewUp(fit.up.data());
  cam->SetParallelScale(S);
}

}  // namespace oristudio::render::detail
