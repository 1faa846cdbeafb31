// The studio's exports read by VTK's own readers (vtkSTLReader, vtkOBJReader): the files other
// tools open are what the studio meant. A sheet of 4 x 4 cells (two triangles each) folded along its middle line, thin and thick.
#include <catch2/catch.hpp>

#include <vtkCellData.h>
#include <vtkFeatureEdges.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include "outputs/export_mesh.h"
#include "common/log.h"
#include "outputs/outputs.h"
#include "test_util.h"

using namespace oristudio::studio;

namespace {

// The test sheet as the export sees a scene's panels: one panel per cell (its two triangles).
SheetSurface cells(const rtest::Frame& f) {
  SheetSurface s;
  s.num_nodes = static_cast<int>(f.points.rows());
  for (size_t t = 0; t < f.polygons.size(); ++t) {
    s.triangulation.triangles.push_back({f.polygons[t][0], f.polygons[t][1], f.polygons[t][2]});
    s.triangulation.triangle_face.push_back(static_cast<int>(t / 2));
  }
  return s;
}

vtkIdType boundary_edges(vtkPolyData* p) {
  vtkNew<vtkFeatureEdges> fe;
  fe->SetInputData(p);
  fe->BoundaryEdgesOn();
  fe->NonManifoldEdgesOn();
  fe->FeatureEdgesOff();
  fe->ManifoldEdgesOff();
  fe->Update();
  return fe->GetOutput()->GetNumberOfCells();
}

}  // namespace

TEST_CASE("VTK reads the binary STL of a thick sheet as a closed solid of volume area x t", "[exports]") {
  rtest::ScratchDir dir;
  Log log(true);
  OutputFiles out(dir.path, log);
  const rtest::Frame f = rtest::folded_sheet(4, 0.6);
  const double t = 0.02;
  out.write("thick.stl", stl_binary(sheet_mesh(cells(f), f.points, t), "OriStudio test"));
  out.write("thin.stl", stl_binary(sheet_mesh(cells(f), f.points, 0), "OriStudio test"));
  CHECK(out.files() == std::vector<std::string>{"thick.stl", "thin.stl"});
  CHECK(dir.temp_files() == 0);

  vtkNew<vtkSTLReader> r;
  r->SetFileName((dir / "thick.stl").c_str());  // the reader merges coincident points
  r->Update();
  vtkPolyData* p = r->GetOutput();
  CHECK(p->GetNumberOfPoints() == 2 * 25);
  CHECK(p->GetNumberOfCells() == 2 * 32 + 2 * 16);  // top, bottom, two per boundary edge
  CHECK(boundary_edges(p) == 0);
  vtkNew<vtkMassProperties> mp;
  mp->SetInputData(p);
  mp->Update();
  // The sheet is 4 x 4, folded along a line of nodes (isometric): area 16. At the fold the
  // offset keeps both panels t thick (the mitre of two slabs), so the volume is exact up to
  // the float32 coordinates of STL.
  CHECK(mp->GetVolume() == Approx(16 * t).epsilon(1e-5));

  vtkNew<vtkSTLReader> thin;
  thin->SetFileName((dir / "thin.stl").c_str());
  thin->Update();
  CHECK(thin->GetOutput()->GetNumberOfCells() == 32);
  CHECK(boundary_edges(thin->GetOutput()) == 16);  // the open sheet's rim
}

TEST_CASE("VTK reads the OBJ with the sheet's vertices, triangles and one group per panel", "[exports]") {
  rtest::ScratchDir dir;
  Log log(true);
  OutputFiles out(dir.path, log);
  const rtest::Frame f = rtest::folded_sheet(4, 0.6);
  out.write("sheet.obj", obj_text(sheet_mesh(cells(f), f.points, 0), "OriStudio test\nsecond line"));
  vtkNew<vtkOBJReader> r;
  r->SetFileName((dir / "sheet.obj").c_str());
  r->Update();
  vtkPolyData* p = r->GetOutput();
  REQUIRE(p->GetNumberOfPoints() == 25);
  CHECK(p->GetNumberOfCells() == 32);
  double maxerr = 0;
  for (vtkIdType i = 0; i < 25; ++i) {
    double x[3];
    p->GetPoint(i, x);
    for (int c = 0; c < 3; ++c) maxerr = std::max(maxerr, std::abs(x[c] - f.points(i, c)));
  }
  CHECK(maxerr < 1e-6);  // VTK stores float
  // vtkOBJReader numbers the groups it meets (cell data "GroupIds"): sixteen panels.
  vtkDataArray* g = p->GetCellData()->GetArray("GroupIds");
  REQUIRE(g);
  double range[2];
  g->GetRange(range);
  CHECK(range[0] == 0);
  CHECK(range[1] == 15);
}
