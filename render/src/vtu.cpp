// VTU per frame plus a hand-written PVD collection.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "base/atomic_file.h"
#include "frame_check.h"
#include "oristudio/render/render.h"

namespace oristudio::render {
namespace {

vtkNew<vtkUnstructuredGrid> make_grid(const Frame& f) {
  vtkNew<vtkUnstructuredGrid> grid;
  const Eigen::Index n = f.points.rows();

  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (Eigen::Index i = 0; i < n; ++i)
    pts->SetPoint(i, f.points(i, 0), f.points(i, 1), f.points.cols() > 2 ? f.points(i, 2) : 0.0);
  grid->SetPoints(pts);

  const vtkIdType n_cells = static_cast<vtkIdType>(f.lines.size() + f.polygons.size());
  grid->AllocateExact(n_cells, static_cast<vtkIdType>(2 * f.lines.size() + 4 * f.polygons.size()));
  for (const auto& l : f.lines) {
    const vtkIdType ids[2] = {l[0], l[1]};
    grid->InsertNextCell(VTK_LINE, 2, ids);
  }
  std::vector<vtkIdType> ids;
  for (const auto& poly : f.polygons) {
    ids.assign(poly.begin(), poly.end());
    grid->InsertNextCell(poly.size() == 3 ? VTK_TRIANGLE : VTK_POLYGON, static_cast<vtkIdType>(ids.size()), ids.data());
  }

  for (const auto& [name, m] : f.point_data) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(static_cast<int>(m.cols()));
    a->SetNumberOfTuples(n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index c = 0; c < m.cols(); ++c) a->SetTypedComponent(i, static_cast<int>(c), m(i, c));
    grid->GetPointData()->AddArray(a);
    // Marking it as the vectors lets ParaView's "Warp By Vector" pick it without configuration.
    if (name == "displacement" && m.cols() == 3) grid->GetPointData()->SetActiveVectors(name.c_str());
  }

  // Bars and panels share one grid; cell_kind lets a viewer threshold one family away.
  vtkNew<vtkIntArray> kind;
  kind->SetName("cell_kind");
  kind->SetNumberOfTuples(n_cells);
  for (vtkIdType c = 0; c < n_cells; ++c) kind->SetValue(c, c < static_cast<vtkIdType>(f.lines.size()) ? 0 : 1);
  grid->GetCellData()->AddArray(kind);

  // Panels get 0 in a bar field and bars 0 in a panel field, rather than NaN: NaN poisons
  // colour-map ranges in most viewers.
  auto add_cell_field = [&](const std::string& name, const Eigen::VectorXd& v, vtkIdType first) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfTuples(n_cells);
    a->Fill(0.0);
    for (Eigen::Index i = 0; i < v.size(); ++i) a->SetValue(first + i, v(i));
    grid->GetCellData()->AddArray(a);
  };
  for (const auto& [name, v] : f.line_data) add_cell_field(name, v, 0);
  for (const auto& [name, v] : f.polygon_data) add_cell_field(name, v, static_cast<vtkIdType>(f.lines.size()));

  // ParaView's convention for a per-file time, so a lone VTU still knows its timestep.
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->SetNumberOfTuples(1);
  t->SetValue(0, f.time);
  grid->GetFieldData()->AddArray(t);
  return grid;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string join(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

}  // namespace

std::vector<std::string> write_vtu_series(const std::vector<Frame>& frames, const std::string& dir,
                                          const std::string& stem) {
  if (stem.empty() || stem.find('/') != std::string::npos)
    throw std::runtime_error("write_vtu_series: stem must be a plain file name, got '" + stem + "'");
  for (size_t i = 0; i < frames.size(); ++i) detail::check_frame(frames[i], "frame " + std::to_string(i));

  std::vector<std::string> written;
  std::vector<std::string> names;
  for (size_t i = 0; i < frames.size(); ++i) {
    char num[32];
    std::snprintf(num, sizeof num, "_%04zu.vtu", i);
    const std::string name = stem + num;
    const std::string path = join(dir, name);

    auto grid = make_grid(frames[i]);
    vtkNew<vtkXMLUnstructuredGridWriter> w;
    w->SetInputData(grid);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();  // raw binary: a third smaller than base64 and faster to load
    w->SetHeaderTypeToUInt64();
    // Writing to memory keeps VTK's own file handling (and its half-written files) out of the
    // way; the atomic writer owns the file system side.
    w->WriteToOutputStringOn();
    if (w->Write() != 1) throw std::runtime_error("cannot write '" + path + "': VTK XML writer failed");
    write_file_atomic(path, w->GetOutputString());
    written.push_back(path);
    names.push_back(name);
  }

  std::ostringstream pvd;
  pvd.imbue(std::locale::classic());  // a German locale would otherwise write "0,5"
  pvd.precision(std::numeric_limits<double>::max_digits10);
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (size_t i = 0; i < frames.size(); ++i)
    pvd << "    <DataSet timestep=\"" << frames[i].time << "\" group=\"\" part=\"0\" file=\"" << xml_escape(names[i])
        << "\"/>\n";
  pvd << "  </Collection>\n</VTKFile>\n";
  const std::string pvd_path = join(dir, stem + ".pvd");
  write_file_atomic(pvd_path, pvd.str());
  written.push_back(pvd_path);
  return written;
}

}  // namespace oristudio::render
