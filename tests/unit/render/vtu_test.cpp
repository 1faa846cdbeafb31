#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <catch2/catch.hpp>
#include <cstdlib>

#include "test_util.h"

using namespace oristudio::render;
using rtest::folded_sheet;

TEST_CASE("write_vtu_series round-trips three frames through VTK's reader", "[render][vtu]") {
  rtest::ScratchDir dir;
  std::vector<Frame> frames;
  for (int k = 0; k < 3; ++k) frames.push_back(folded_sheet(2, 0.4 * k, 0.25 * k + 0.125));

  const auto written = write_vtu_series(frames, dir.path, "fold");
  REQUIRE(written.size() == 4);
  CHECK(written[0] == dir / "fold_0000.vtu");
  CHECK(written[2] == dir / "fold_0002.vtu");
  CHECK(written[3] == dir / "fold.pvd");  // PVD last
  CHECK(dir.temp_files() == 0);
  CHECK(dir.files().size() == 4);

  for (int k = 0; k < 3; ++k) {
    const Frame& f = frames[k];
    vtkNew<vtkXMLUnstructuredGridReader> r;
    r->SetFileName(written[k].c_str());
    r->Update();
    vtkUnstructuredGrid* g = r->GetOutput();
    REQUIRE(g->GetNumberOfPoints() == f.points.rows());
    const size_t n_cells = f.lines.size() + f.polygons.size();
    REQUIRE(g->GetNumberOfCells() == static_cast<vtkIdType>(n_cells));
    CHECK(g->GetCellType(0) == VTK_LINE);
    CHECK(g->GetCellType(static_cast<vtkIdType>(f.lines.size())) == VTK_TRIANGLE);

    for (Eigen::Index i = 0; i < f.points.rows(); ++i) {
      double p[3];
      g->GetPoint(i, p);
      for (int c = 0; c < 3; ++c) CHECK(p[c] == Approx(f.points(i, c)).margin(1e-12));
    }

    vtkDataArray* disp = g->GetPointData()->GetArray("displacement");
    REQUIRE(disp != nullptr);
    REQUIRE(disp->GetNumberOfComponents() == 3);
    REQUIRE(disp->GetNumberOfTuples() == f.points.rows());
    const Eigen::MatrixXd& d = f.point_data.at("displacement");
    double max_abs = 0;
    for (Eigen::Index i = 0; i < d.rows(); ++i)
      for (int c = 0; c < 3; ++c) {
        CHECK(disp->GetComponent(i, c) == Approx(d(i, c)).margin(1e-12));
        max_abs = std::max(max_abs, std::abs(d(i, c)));
      }
    if (k > 0) CHECK(max_abs > 0.1);  // the fold really moved something

    vtkDataArray* strain = g->GetCellData()->GetArray("strain");
    REQUIRE(strain != nullptr);
    REQUIRE(strain->GetNumberOfTuples() == static_cast<vtkIdType>(n_cells));
    for (size_t b = 0; b < f.lines.size(); ++b)
      CHECK(strain->GetComponent(static_cast<vtkIdType>(b), 0) ==
            Approx(f.line_data.at("strain")(static_cast<Eigen::Index>(b))));
    for (size_t c = f.lines.size(); c < n_cells; ++c) CHECK(strain->GetComponent(static_cast<vtkIdType>(c), 0) == 0.0);
  }

  // Debian's VTK has no vtkPVDReader (it is ParaView's), so parse the collection as XML.
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(written[3].c_str());
  REQUIRE(parser->Parse() == 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  REQUIRE(root != nullptr);
  CHECK(std::string(root->GetName()) == "VTKFile");
  CHECK(std::string(root->GetAttribute("type")) == "Collection");
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  REQUIRE(coll != nullptr);
  REQUIRE(coll->GetNumberOfNestedElements() == 3);
  for (int k = 0; k < 3; ++k) {
    vtkXMLDataElement* ds = coll->GetNestedElement(k);
    CHECK(std::string(ds->GetName()) == "DataSet");
    double t = -1;
    REQUIRE(ds->GetScalarAttribute("timestep", t));
    CHECK(t == frames[k].time);  // written with full precision
    const std::string file = ds->GetAttribute("file");
    CHECK(file == "fold_000" + std::to_string(k) + ".vtu");  // relative to the PVD
    CHECK(rtest::file_exists(dir / file));
  }
}

TEST_CASE("write_vtu_series handles bare bars, 2-column points and a trailing slash", "[render][vtu]") {
  rtest::ScratchDir dir;
  Frame f;
  f.points.resize(3, 2);
  f.points << 0, 0, 1, 0, 1, 1;
  f.lines = {{0, 1}, {1, 2}};
  f.polygons = {{0, 1, 2}};
  f.time = 1.0 / 3.0;
  const auto written = write_vtu_series({f}, dir.path + "/", "bars");
  REQUIRE(written.size() == 2);
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName(written[0].c_str());
  r->Update();
  CHECK(r->GetOutput()->GetNumberOfPoints() == 3);
  CHECK(r->GetOutput()->GetNumberOfCells() == 3);
  double p[3];
  r->GetOutput()->GetPoint(2, p);
  CHECK(p[2] == 0.0);

  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(written[1].c_str());
  REQUIRE(parser->Parse() == 1);
  double t = 0;
  parser->GetRootElement()
      ->FindNestedElementWithName("Collection")
      ->GetNestedElement(0)
      ->GetScalarAttribute("timestep", t);
  CHECK(t == f.time);
}

TEST_CASE("write_vtu_series rejects inconsistent frames before writing", "[render][vtu]") {
  rtest::ScratchDir dir;
  Frame good = folded_sheet(1, 0);
  Frame bad_index = good;
  bad_index.lines.push_back({0, 99});
  CHECK_THROWS_WITH(write_vtu_series({good, bad_index}, dir.path, "x"),
                    Catch::Contains("frame 1") && Catch::Contains("node 99"));
  Frame bad_field = good;
  bad_field.line_data["strain"] = Eigen::VectorXd::Zero(2);
  CHECK_THROWS_WITH(write_vtu_series({bad_field}, dir.path, "x"), Catch::Contains("strain"));
  CHECK(dir.files().empty());
}
