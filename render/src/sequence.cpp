// One render session for a sequence of frames (render.h, SequenceRenderer): the pipeline is
// built once and each frame only moves the points and refreshes the scalars.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "base/atomic_file.h"

#include "camera.h"
#include "chart.h"
#include "frame_check.h"
#include "offscreen.h"
#include "oristudio/render/render.h"

namespace oristudio::render {
namespace {

double z_of(const Eigen::MatrixXd& p, Eigen::Index i) { return p.cols() > 2 ? p(i, 2) : 0.0; }

// `dz` lifts a whole layer towards a camera looking down -z (see the 2D layering below).
void set_points(vtkPoints* pts, const Eigen::MatrixXd& p, double dz) {
  pts->SetNumberOfPoints(p.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i) pts->SetPoint(i, p(i, 0), p(i, 1), z_of(p, i) + dz);
  pts->Modified();
}

vtkSmartPointer<vtkPoints> new_points() {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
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

vtkSmartPointer<vtkCellArray> line_cells(const std::vector<std::array<int, 2>>& lines) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& l : lines) {
    const vtkIdType ids[2] = {l[0], l[1]};
    cells->InsertNextCell(2, ids);
  }
  return cells;
}

// Viridis at five stops: perceptually uniform, readable in greyscale and by the colour-blind.
vtkSmartPointer<vtkLookupTable> viridis(double lo, double hi) {
  static const double stops[5][3] = {{0.267, 0.005, 0.329},
                                     {0.229, 0.322, 0.546},
                                     {0.128, 0.567, 0.551},
                                     {0.369, 0.789, 0.383},
                                     {0.993, 0.906, 0.144}};
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const double t = 4.0 * i / (n - 1);
    const int k = std::min(3, static_cast<int>(t));
    const double f = t - k;
    lut->SetTableValue(i, stops[k][0] + f * (stops[k + 1][0] - stops[k][0]),
                       stops[k][1] + f * (stops[k + 1][1] - stops[k][1]),
                       stops[k][2] + f * (stops[k + 1][2] - stops[k][2]), 1.0);
  }
  lut->SetTableRange(lo, hi);
  lut->SetBelowRangeColor(stops[0][0], stops[0][1], stops[0][2], 1);
  lut->SetAboveRangeColor(stops[4][0], stops[4][1], stops[4][2], 1);
  lut->UseBelowRangeColorOn();
  lut->UseAboveRangeColorOn();
  return lut;
}

void crease_color(LineKind k, unsigned char* rgb) {
  static const unsigned char c[5][3] = {{31, 36, 51},     // plain bar: near black-blue, as before
                                        {214, 39, 40},    // mountain: red
                                        {31, 95, 214},    // valley: blue
                                        {150, 150, 150},  // flat / facet: grey
                                        {0, 0, 0}};       // boundary: black
  const auto* s = c[static_cast<int>(k)];
  rgb[0] = s[0], rgb[1] = s[1], rgb[2] = s[2];
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct SequenceRenderer::Impl {
  SnapshotOptions o;
  std::string what;
  size_t nodes = 0, nlines = 0, npolys = 0;
  bool planar = false;
  double layer = 0;
  std::vector<double> bounds;
  detail::FieldTarget target = detail::FieldTarget::None;
  vtkSmartPointer<vtkRenderWindow> win;
  vtkSmartPointer<vtkRenderer> ren;
  vtkSmartPointer<vtkPoints> pts, back_pts, front_pts;  // the 2D layers: panels behind, nodes in front
  vtkSmartPointer<vtkDoubleArray> scalars;
  vtkSmartPointer<vtkTextActor> title;
  int title_font = 0;                 // the title's font size, shrunk per frame when its text is wider than
  double title_room = 0;              // this, the shape's width less the margins (pixels)
  vtkSmartPointer<vtkChartXY> chart;  // the profile beside the shape; its last plot is the marker
  vtkSmartPointer<vtkWindowToImageFilter> grab;
  vtkSmartPointer<vtkPNGWriter> encoder;
  RenderTiming timing;

  void build(const Frame& f);
  void add_panels(const Frame& f);
  void add_lines(const Frame& f, double line_width);
  void add_nodes(const Frame& f, double line_width);
  void add_ghost(const Frame& f, double line_width);
  double add_color_bar(double px, int shape_width);
  void add_profile();
  void update(const Frame& f);
};

void SequenceRenderer::Impl::build(const Frame& f) {
  nodes = static_cast<size_t>(f.points.rows());
  nlines = f.lines.size();
  npolys = f.polygons.size();
  if (!o.bounds.empty() && o.bounds.size() != 6)
    throw std::runtime_error(what + ": bounds must have 6 values, got " + std::to_string(o.bounds.size()));
  bounds = o.bounds.empty() ? frames_bounds({f}) : o.bounds;
  if (!o.color.field.empty()) {
    target = detail::field_target(f, o.color.field);
    if (target == detail::FieldTarget::None)
      throw std::runtime_error(what + ": the frame has no field '" + o.color.field + "' to colour by");
    if (target == detail::FieldTarget::PanelPoints && f.polygons.empty()) target = detail::FieldTarget::Lines;
    if (!(o.color.min <= o.color.max)) {
      const auto r = field_range({f}, o.color.field);
      o.color.min = r[0], o.color.max = r[1];
    }
    // A constant field still needs a range to map: a tiny interval around it.
    if (o.color.max - o.color.min <= 1e-12 * std::max(1.0, std::abs(o.color.max))) {
      const double h = 1e-9 * std::max(1.0, std::abs(o.color.max));
      o.color.min -= h, o.color.max += h;
    }
  }
  if (o.ghost.rows() > 0 && static_cast<size_t>(o.ghost.rows()) != nodes)
    throw std::runtime_error(what + ": the ghost has " + std::to_string(o.ghost.rows()) + " nodes, the frame " +
                             std::to_string(nodes));
  const detail::CameraFit fit = detail::camera_fit(bounds, o, what);
  planar = fit.planar;

  win = detail::make_offscreen_window(o.width, o.height, what);
  ren = vtkSmartPointer<vtkRenderer>::New();
  ren->SetBackground(1, 1, 1);
  // FXAA doubles the CPU time of a frame on llvmpipe (bench/render_sequence.cpp); the line and
  // point imposters are smooth enough without it at the default sizes.
  ren->SetUseFXAA(o.antialias);
  if (!o.opaque_panels && !f.polygons.empty()) {
    // Translucent panels overlap in depth; peeling blends them in the right order.
    ren->SetUseDepthPeeling(true);
    ren->SetMaximumNumberOfPeels(8);
    ren->SetOcclusionRatio(0.0);
    win->SetAlphaBitPlanes(1);
  }
  win->AddRenderer(ren);
  // With a profile beside it, the shape has the left part of the image.
  const bool profile = !o.profile.series.empty();
  if (profile && !(o.profile.fraction > 0 && o.profile.fraction < 1))
    throw std::runtime_error(what + ": profile.fraction must be in (0, 1)");
  const int shape_width = profile ? static_cast<int>(std::lround(o.width * (1 - o.profile.fraction))) : o.width;
  const double px = std::min(shape_width, o.height) / 800.0;  // sizes below are tuned for an 800-pixel image
  if (profile) {
    ren->SetViewport(0, 0, static_cast<double>(shape_width) / o.width, 1);
    add_profile();
  }

  // Panels are drawn after the opaque bars when translucent, and with an equal depth they would
  // blend over them. VTK's per-mapper polygon offsets are ignored unless the process-global
  // coincident-topology mode is switched on, which a library should not do; so in the 2D view
  // the layers are separated in z instead (ghost and panels behind, nodes in front). In 3D the
  // line and point imposters are rounded towards the camera and win the depth test by themselves.
  layer = planar ? 1e-3 * fit.size : 0;
  pts = new_points();
  back_pts = layer > 0 ? new_points() : pts;
  front_pts = layer > 0 ? new_points() : pts;

  const double line_width = std::max(3.0, 3.0 * px);
  if (o.ghost.rows() > 0) add_ghost(f, line_width);
  if (!f.polygons.empty()) add_panels(f);
  if (!f.lines.empty()) add_lines(f, line_width);
  if (o.show_nodes && nodes > 0) add_nodes(f, line_width);

  double title_band = 0;
  if (!o.title.empty()) {
    const int font = std::max(12, static_cast<int>(std::lround(24 * px)));
    title = vtkSmartPointer<vtkTextActor>::New();
    vtkTextProperty* tp = title->GetTextProperty();
    tp->SetFontSize(font);
    tp->SetColor(0.1, 0.1, 0.1);
    tp->SetJustificationToLeft();
    tp->SetVerticalJustificationToTop();
    const double pad = std::max(6.0, 12 * px);
    title->SetDisplayPosition(static_cast<int>(pad), static_cast<int>(o.height - pad));
    ren->AddActor2D(title);
    title_font = font;
    title_room = shape_width - 2 * pad;
    title_band = std::min(0.3, (1.4 * font + 2 * pad) / o.height);
  }
  double right_band = 0;
  if (target != detail::FieldTarget::None) {
    right_band = add_color_bar(px, shape_width);
  }
  detail::place_camera(ren->GetActiveCamera(), fit, static_cast<double>(shape_width) / o.height, title_band,
                       right_band);

  grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();  // off-screen rendering only has a back buffer worth reading
  grab->ShouldRerenderOff();   // render() renders once itself
  encoder = vtkSmartPointer<vtkPNGWriter>::New();
  encoder->SetInputConnection(grab->GetOutputPort());
  encoder->WriteToMemoryOn();       // the atomic writer owns the file; VTK would leave partial files
  encoder->SetCompressionLevel(1);  // 3-4x faster than the default 5, files ~15% larger
}

void SequenceRenderer::Impl::add_panels(const Frame& f) {
  vtkNew<vtkCellArray> polys;
  for (const auto& poly : f.polygons) {
    polys->InsertNextCell(static_cast<vtkIdType>(poly.size()));
    for (int v : poly) polys->InsertCellPoint(v);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(back_pts);
  pd->SetPolys(polys);
  auto a = actor_for(pd);
  vtkProperty* p = a->GetProperty();
  p->SetColor(0.62, 0.78, 0.93);
  // Mostly ambient: a panel seen at a grazing angle should still read as a light panel (and a
  // colour-mapped one as its value).
  p->SetAmbient(0.55);
  p->SetDiffuse(0.5);
  p->SetLighting(!planar);
  if (o.opaque_panels) {
    vtkNew<vtkProperty> back;
    back->DeepCopy(p);
    back->SetColor(0.93, 0.80, 0.60);
    a->SetBackfaceProperty(back);
  } else {
    p->SetOpacity(0.65);
  }
  if (target == detail::FieldTarget::PanelCells || target == detail::FieldTarget::PanelPoints) {
    scalars = vtkSmartPointer<vtkDoubleArray>::New();
    scalars->SetName(o.color.field.c_str());
    auto* m = vtkPolyDataMapper::SafeDownCast(a->GetMapper());
    if (target == detail::FieldTarget::PanelCells) {
      pd->GetCellData()->SetScalars(scalars);
      m->SetScalarModeToUseCellData();
    } else {
      pd->GetPointData()->SetScalars(scalars);
      m->SetScalarModeToUsePointData();
      m->InterpolateScalarsBeforeMappingOn();  // a true gradient across a panel, not Gouraud of colours
    }
    m->SetLookupTable(viridis(o.color.min, o.color.max));
    m->UseLookupTableScalarRangeOn();
    m->ScalarVisibilityOn();
  }
  ren->AddActor(a);
}

void SequenceRenderer::Impl::add_lines(const Frame& f, double line_width) {
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(line_cells(f.lines));
  auto a = actor_for(pd);
  auto* m = vtkPolyDataMapper::SafeDownCast(a->GetMapper());
  a->GetProperty()->SetColor(0.12, 0.14, 0.20);
  a->GetProperty()->SetLineWidth(static_cast<float>(line_width));
  if (target == detail::FieldTarget::Lines) {
    scalars = vtkSmartPointer<vtkDoubleArray>::New();
    scalars->SetName(o.color.field.c_str());
    const bool on_points = detail::field_target(f, o.color.field) == detail::FieldTarget::PanelPoints;
    if (on_points) {
      pd->GetPointData()->SetScalars(scalars);
      m->SetScalarModeToUsePointData();
    } else {
      pd->GetCellData()->SetScalars(scalars);
      m->SetScalarModeToUseCellData();
    }
    m->SetLookupTable(viridis(o.color.min, o.color.max));
    m->UseLookupTableScalarRangeOn();
    m->ScalarVisibilityOn();
  } else if (o.crease_colors && !f.line_kinds.empty()) {
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(f.lines.size()));
    for (size_t i = 0; i < f.lines.size(); ++i) crease_color(f.line_kinds[i], rgb->GetPointer(3 * i));
    pd->GetCellData()->SetScalars(rgb);
    m->SetScalarModeToUseCellData();
    m->SetColorModeToDirectScalars();
    m->ScalarVisibilityOn();
  }
  // Shaded line imposters read as tubes in 3D without the cost of a tube filter; in 2D flat
  // lines are crisper. Unlit, so that crease colours keep their hue.
  if (!planar) a->GetProperty()->SetRenderLinesAsTubes(true);
  a->GetProperty()->SetLighting(!planar && !o.crease_colors);
  ren->AddActor(a);
}

void SequenceRenderer::Impl::add_nodes(const Frame& f, double line_width) {
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < f.points.rows(); ++i) verts->InsertNextCell(1, &i);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(front_pts);
  pd->SetVerts(verts);
  auto a = actor_for(pd);
  a->GetProperty()->SetColor(0.80, 0.22, 0.12);
  a->GetProperty()->SetPointSize(static_cast<float>(2.6 * line_width));
  a->GetProperty()->SetRenderPointsAsSpheres(true);
  ren->AddActor(a);
}

// The undeformed bars, light and thin, furthest back in 2D.
void SequenceRenderer::Impl::add_ghost(const Frame& f, double line_width) {
  auto gp = new_points();
  set_points(gp, o.ghost, -2 * layer);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(gp);
  pd->SetLines(line_cells(f.lines));
  auto a = actor_for(pd);
  a->GetProperty()->SetColor(0.72, 0.72, 0.72);
  a->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, line_width / 2)));
  a->GetProperty()->SetLighting(false);
  ren->AddActor(a);
}

void SequenceRenderer::Impl::add_profile() {
  detail::check_series(o.profile.series, what);
  const Series& marker = o.profile.series.back();
  if (marker.x.size() != 1 || !std::isfinite(marker.x[0]) || !std::isfinite(marker.y[0]))
    throw std::runtime_error(what + ": the profile's last series (the marker) must have one finite point");
  vtkNew<vtkRenderer> side;
  side->SetBackground(1, 1, 1);
  side->SetViewport(1 - o.profile.fraction, 0, 1, 1);
  win->AddRenderer(side);
  vtkNew<vtkContextActor> actor;
  chart = vtkSmartPointer<vtkChartXY>::New();
  actor->GetScene()->AddItem(chart);
  actor->GetScene()->SetRenderer(side);
  side->AddActor(actor);
  PlotOptions po = o.profile.plot;
  po.width = static_cast<int>(std::lround(o.width * o.profile.fraction));
  po.height = o.height;
  detail::fill_chart(chart, o.profile.series, po);
  if (chart->GetNumberOfPlots() == 0) chart = nullptr;  // nothing finite to mark
}

// The colour bar at the right of the shape, its title above it, right-aligned (VTK centres a
// scalar bar's title on the bar and does not wrap it: a long one would leave the image); returns
// the fraction of the shape's width the bar takes.
double SequenceRenderer::Impl::add_color_bar(double px, int shape_width) {
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(viridis(o.color.min, o.color.max));
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->SetUnconstrainedFontSize(true);
  const int font = std::max(10, static_cast<int>(std::lround(17 * px)));
  vtkTextProperty* lp = bar->GetLabelTextProperty();
  lp->SetColor(0.1, 0.1, 0.1);
  lp->SetFontSize(font);
  lp->BoldOff();
  lp->ItalicOff();
  lp->ShadowOff();
  bar->SetTextPositionToPrecedeScalarBar();
  // Labels such as "1.14e-05" (about 0.6 em a character) and a bar of 22 px at 800 pixels.
  const double width_px = 0.62 * font * 8 + 30 * std::max(px, 0.5) + 10;
  const double w = std::min(0.4, width_px / shape_width);
  bar->SetBarRatio(std::min(0.5, 22 * std::max(px, 0.5) / width_px));
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(1.0 - w - 0.01, 0.05);
  bar->SetWidth(w);
  bar->SetHeight(0.68);
  bar->SetMaximumWidthInPixels(static_cast<int>(w * shape_width));
  ren->AddActor2D(bar);

  vtkNew<vtkTextActor> t;
  t->SetInput((o.color.label.empty() ? o.color.field : o.color.label).c_str());
  vtkTextProperty* tp = t->GetTextProperty();
  tp->SetColor(0.1, 0.1, 0.1);
  tp->SetFontSize(font);
  tp->SetJustificationToRight();
  tp->SetVerticalJustificationToBottom();
  t->SetDisplayPosition(static_cast<int>(shape_width - std::max(12.0, 16 * px)), static_cast<int>(0.76 * o.height));
  ren->AddActor2D(t);
  return w + 0.02;
}

void SequenceRenderer::Impl::update(const Frame& f) {
  if (static_cast<size_t>(f.points.rows()) != nodes || f.lines.size() != nlines || f.polygons.size() != npolys)
    throw std::runtime_error(what + ": the frame has " + std::to_string(f.points.rows()) + " nodes, " +
                             std::to_string(f.lines.size()) + " bars and " + std::to_string(f.polygons.size()) +
                             " polygons, the sequence " + std::to_string(nodes) + ", " + std::to_string(nlines) +
                             " and " + std::to_string(npolys));
  set_points(pts, f.points, 0);
  if (layer > 0) {
    set_points(back_pts, f.points, -layer);
    set_points(front_pts, f.points, layer);
  }
  if (scalars) {
    const Eigen::VectorXd v = detail::field_values(f, o.color.field);
    if (v.size() == 0) throw std::runtime_error(what + ": the frame has no field '" + o.color.field + "'");
    scalars->SetNumberOfTuples(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) scalars->SetValue(i, v[i]);
    scalars->Modified();
  }
  // Clip against both the fixed bounds and what this frame actually spans, so a node that
  // leaves the bounds is still drawn rather than cut away.
  double clip[6];
  const auto fb = frames_bounds({f});
  for (int k = 0; k < 6; ++k) {
    const double b = bounds.empty() ? 0 : bounds[k];
    clip[k] = fb.empty() ? b : (k % 2 ? std::max(b, fb[k]) : std::min(b, fb[k]));
  }
  clip[4] -= 3 * layer;
  clip[5] += 3 * layer;
  ren->ResetCameraClippingRange(clip);
}

SequenceRenderer::SequenceRenderer(const Frame& topology, const SnapshotOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->o = options;
  impl_->what = "render";
  detail::check_frame(topology, impl_->what);
  impl_->build(topology);
}

SequenceRenderer::~SequenceRenderer() = default;

const RenderTiming& SequenceRenderer::timing() const { return impl_->timing; }

void SequenceRenderer::render(const Frame& frame, const std::string& png, const std::string& title,
                              std::array<double, 2> marker) {
  Impl& m = *impl_;
  auto t0 = std::chrono::steady_clock::now();
  detail::check_frame(frame, "render('" + png + "')");
  m.update(frame);
  if (m.title) {
    m.title->SetInput(title.empty() ? m.o.title.c_str() : title.c_str());
    // A long title (design tag, axis, energy) must not run past the shape into the profile or
    // off the image: shrink its font to fit.
    m.title->GetTextProperty()->SetFontSize(m.title_font);
    double size[2];
    m.title->GetSize(m.ren, size);
    if (size[0] > m.title_room)
      m.title->GetTextProperty()->SetFontSize(
          std::max(8, static_cast<int>(std::floor(m.title_font * m.title_room / size[0]))));
  }
  if (m.chart && std::isfinite(marker[0]) && std::isfinite(marker[1])) {
    vtkTable* t = m.chart->GetPlot(m.chart->GetNumberOfPlots() - 1)->GetInput();
    t->SetValue(0, 0, marker[0]);
    t->SetValue(0, 1, marker[1]);
    t->Modified();
  }
  m.timing.update += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  m.win->Render();
  m.grab->Modified();
  m.grab->Update();
  int dims[3];
  m.grab->GetOutput()->GetDimensions(dims);
  if (dims[0] != m.o.width || dims[1] != m.o.height)
    throw std::runtime_error("cannot write '" + png + "': rendered " + std::to_string(dims[0]) + " x " +
                             std::to_string(dims[1]) + " pixels instead of " + std::to_string(m.o.width) + " x " +
                             std::to_string(m.o.height));
  m.timing.gl += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  m.encoder->Modified();
  m.encoder->Write();
  vtkUnsignedCharArray* bytes = m.encoder->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("cannot write '" + png + "': PNG encoding failed");
  m.timing.encode += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  write_file_atomic(png, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                     static_cast<size_t>(bytes->GetNumberOfValues())));
  m.timing.write += seconds_since(t0);
  ++m.timing.frames;
}

}  // namespace oristudio::render
