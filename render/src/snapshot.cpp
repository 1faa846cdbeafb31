// Off-screen PNG of one deformed bar-and-hinge frame.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frame_check.h"
#include "offscreen.h"
#include "oristudio/render/render.h"

namespace oristudio::render {
namespace {

using Vec3 = Eigen::Vector3d;

double z_of(const Eigen::MatrixXd& p, Eigen::Index i) { return p.cols() > 2 ? p(i, 2) : 0.0; }

// `dz` lifts a whole layer towards a camera looking down -z (see the 2D layering below).
vtkSmartPointer<vtkPoints> make_points(const Frame& f, double dz) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(f.points.rows());
  for (Eigen::Index i = 0; i < f.points.rows(); ++i)
    pts->SetPoint(i, f.points(i, 0), f.points(i, 1), z_of(f.points, i) + dz);
  return pts;
}

vtkSmartPointer<vtkActor> actor_for(vtkPolyData* pd) {
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(pd);
  m->ScalarVisibilityOff();
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  return a;
}

// Image-space layout shared by the 2D and 3D cameras: the structure is fitted into the image
// minus a margin and minus a band at the top for the title, from the bounds alone, so frames
// rendered with the same bounds line up pixel for pixel.
struct Fit {
  double half_w, half_h;  // half extents of the structure along the camera's right / up axes
};

void place_camera(vtkCamera* cam, const Vec3& center, const Vec3& toward_eye, const Vec3& up,
                  const Fit& fit, double aspect, double title_band, double depth) {
  const double margin = 1.12;
  double s0 = std::max(fit.half_h, fit.half_w / aspect) * margin;
  if (!(s0 > 0)) s0 = 1;
  // Visible half height S with the top `title_band` fraction of 2S reserved:
  // S (1 - t) = s0, and the focal point moves up by t S to keep the structure below the title.
  const double S = s0 / (1 - title_band);
  const Vec3 focal = center + up.normalized() * (title_band * S);
  const Vec3 eye = focal + toward_eye.normalized() * depth;
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(focal.data());
  cam->SetPosition(eye.data());
  cam->SetViewUp(up.data());
  cam->SetParallelScale(S);
}

}  // namespace

std::vector<double> frames_bounds(const std::vector<Frame>& frames) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> b{inf, -inf, inf, -inf, inf, -inf};
  bool any = false;
  for (const auto& f : frames)
    for (Eigen::Index i = 0; i < f.points.rows(); ++i) {
      const double p[3] = {f.points(i, 0), f.points.cols() > 1 ? f.points(i, 1) : 0.0,
                           z_of(f.points, i)};
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(p[k])) continue;  // one diverged node must not hide the rest
        b[2 * k] = std::min(b[2 * k], p[k]);
        b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
        any = true;
      }
    }
  if (!any) return {};
  return b;
}

void render_snapshot(const Frame& frame, const SnapshotOptions& options, const std::string& png) {
  const std::string what = "render_snapshot('" + png + "')";
  detail::check_frame(frame, what);
  if (!options.bounds.empty() && options.bounds.size() != 6)
    throw std::runtime_error(what + ": bounds must have 6 values, got " +
                             std::to_string(options.bounds.size()));

  std::vector<double> b = options.bounds.empty() ? frames_bounds({frame}) : options.bounds;
  if (b.empty()) b = {-1, 1, -1, 1, 0, 0};
  for (int k = 0; k < 3; ++k)
    if (!(b[2 * k] <= b[2 * k + 1])) b[2 * k] = b[2 * k + 1] = 0;
  const Vec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const Vec3 center = (lo + hi) / 2, ext = hi - lo;
  const double size = std::max(ext.maxCoeff(), 1e-12);

  bool planar;
  if (options.view == "2d" || options.view == "top" || options.view == "xy")
    planar = true;
  else if (options.view == "3d" || options.view == "iso")
    planar = false;
  else if (options.view == "auto")
    planar = ext.z() <= 1e-9 * size;
  else
    throw std::runtime_error(what + ": unknown view '" + options.view +
                             "' (expected auto, 2d or 3d)");

  auto win = detail::make_offscreen_window(options.width, options.height, what);
  const int w = options.width, h = options.height;
  const double px = std::min(w, h) / 800.0;  // sizes below are tuned for an 800-pixel image

  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  ren->SetUseFXAA(true);
  // Folded panels overlap in depth; peeling blends them in the right order.
  ren->SetUseDepthPeeling(true);
  ren->SetMaximumNumberOfPeels(8);
  ren->SetOcclusionRatio(0.0);
  win->SetAlphaBitPlanes(1);
  win->AddRenderer(ren);

  // Translucent panels are drawn after the opaque bars, and with an equal depth they would
  // blend over them. VTK's per-mapper polygon offsets are ignored unless the process-global
  // coincident-topology mode is switched on, which a library should not do; so in the 2D view
  // the layers are separated in z instead (panels behind, nodes in front). In 3D the line and
  // point imposters are rounded towards the camera and win the depth test by themselves.
  const double layer = planar ? 1e-3 * size : 0;
  auto pts = make_points(frame, 0);

  if (!frame.polygons.empty()) {
    vtkNew<vtkCellArray> polys;
    for (const auto& poly : frame.polygons) {
      polys->InsertNextCell(static_cast<vtkIdType>(poly.size()));
      for (int v : poly) polys->InsertCellPoint(v);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(layer > 0 ? make_points(frame, -layer) : pts);
    pd->SetPolys(polys);
    auto a = actor_for(pd);
    a->GetProperty()->SetColor(0.62, 0.78, 0.93);
    a->GetProperty()->SetOpacity(0.65);
    // Mostly ambient: a panel seen at a grazing angle should still read as a light panel.
    a->GetProperty()->SetAmbient(0.55);
    a->GetProperty()->SetDiffuse(0.5);
    a->GetProperty()->SetLighting(!planar);
    ren->AddActor(a);
  }

  const double line_width = std::max(3.0, 3.0 * px);
  if (!frame.lines.empty()) {
    vtkNew<vtkCellArray> lines;
    for (const auto& l : frame.lines) {
      const vtkIdType ids[2] = {l[0], l[1]};
      lines->InsertNextCell(2, ids);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetLines(lines);
    auto a = actor_for(pd);
    a->GetProperty()->SetColor(0.12, 0.14, 0.20);
    a->GetProperty()->SetLineWidth(static_cast<float>(line_width));
    // Shaded line imposters read as tubes in 3D without the cost of a tube filter; in 2D flat
    // lines are crisper.
    if (!planar) a->GetProperty()->SetRenderLinesAsTubes(true);
    a->GetProperty()->SetLighting(!planar);
    ren->AddActor(a);
  }

  if (options.show_nodes && frame.points.rows() > 0) {
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < frame.points.rows(); ++i) verts->InsertNextCell(1, &i);
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(layer > 0 ? make_points(frame, layer) : pts);
    pd->SetVerts(verts);
    auto a = actor_for(pd);
    a->GetProperty()->SetColor(0.80, 0.22, 0.12);
    a->GetProperty()->SetPointSize(static_cast<float>(2.6 * line_width));
    a->GetProperty()->SetRenderPointsAsSpheres(true);
    ren->AddActor(a);
  }

  double title_band = 0;
  if (!options.title.empty()) {
    const int font = std::max(12, static_cast<int>(std::lround(24 * px)));
    vtkNew<vtkTextActor> t;
    t->SetInput(options.title.c_str());
    vtkTextProperty* tp = t->GetTextProperty();
    tp->SetFontSize(font);
    tp->SetColor(0.1, 0.1, 0.1);
    tp->SetJustificationToLeft();
    tp->SetVerticalJustificationToTop();
    const double pad = std::max(6.0, 12 * px);
    t->SetDisplayPosition(static_cast<int>(pad), static_cast<int>(h - pad));
    ren->AddActor2D(t);
    title_band = std::min(0.3, (1.4 * font + 2 * pad) / h);
  }

  vtkCamera* cam = ren->GetActiveCamera();
  const double aspect = static_cast<double>(w) / h;
  const double depth = 4 * size + 1;
  if (planar) {
    place_camera(cam, center, Vec3::UnitZ(), Vec3::UnitY(), {ext.x() / 2, ext.y() / 2}, aspect,
                 title_band, depth);
  } else {
    // Isometric-ish: looking down at the folded sheet from the front-right, z up.
    const Vec3 toward(1.0, -1.3, 1.1);
    const Vec3 up0 = Vec3::UnitZ();
    const Vec3 right = up0.cross(toward).normalized();
    const Vec3 up = toward.cross(right).normalized();
    Fit fit{0, 0};
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                        (c & 4) ? hi.z() : lo.z());
      const Vec3 d = corner - center;
      fit.half_w = std::max(fit.half_w, std::abs(d.dot(right)));
      fit.half_h = std::max(fit.half_h, std::abs(d.dot(up)));
    }
    place_camera(cam, center, toward, up, fit, aspect, title_band, depth);
  }
  // Clip against both the fixed bounds and what this frame actually spans, so a node that
  // leaves the bounds is still drawn rather than cut away.
  double clip[6];
  const auto fb = frames_bounds({frame});
  for (int k = 0; k < 6; ++k)
    clip[k] = fb.empty() ? b[k] : (k % 2 ? std::max(b[k], fb[k]) : std::min(b[k], fb[k]));
  clip[4] -= 2 * layer;
  clip[5] += 2 * layer;
  ren->ResetCameraClippingRange(clip);

  detail::capture_png(win, png);
}

}  // namespace oristudio::render
