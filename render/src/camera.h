#pragma once
// The camera of a snapshot or sequence, from fixed bounds and a named view (SnapshotOptions::view).
#include <Eigen/Dense>

#include <string>
#include <vector>

#include "oristudio/render/render.h"

class vtkCamera;

namespace oristudio::render::detail {

/// Image-space layout shared by every view: the structure is fitted into the image minus a
/// margin, a band at the top for the title and one at the right for a colour bar, from the
/// bounds alone, so frames rendered with the same bounds line up pixel for pixel.
struct CameraFit {
  bool planar = false;  ///< looking down -z at a flat structure (2D drawing: no lighting, layers)
  double size = 1;      ///< largest extent of the bounds
  Eigen::Vector3d center, toward_eye, up;
  double half_w = 0, half_h = 0;  ///< half extents along the camera's right / up axes
};

/// The fit of `bounds` (6 values; empty: a unit square) for `options.view`; throws
/// std::runtime_error (prefixed by `what`) for an unknown view.
CameraFit camera_fit(std::vector<double> bounds, const SnapshotOptions& options, const std::string& what);

/// Places a parallel-projection camera for `fit` in an image of `aspect` = width / height with
/// the top `title_band` and right `right_band` fractions of the image kept free.
void place_camera(vtkCamera* cam, const CameraFit& fit, double aspect, double title_band, double right_band);

}  // namespace oristudio::render::detail
