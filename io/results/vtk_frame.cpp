#include "io/results/vtk_frame.hpp"

#include <stdexcept>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

namespace si::io {
namespace {

constexpr const char* kUnits = "si_units";

void check_size(const FieldArray& f, std::size_t count, const char* where) {
  if (f.components < 1 || f.values.size() != static_cast<std::size_t>(f.components) * count)
    throw std::invalid_argument("vtk adaptor: " + std::string(where) + " field '" + f.name +
                                "' has " + std::to_string(f.values.size()) + " values, expected " +
                                std::to_string(count) + " x " + std::to_string(f.components));
}

vtkSmartPointer<vtkDoubleArray> to_array(const FieldArray& f, std::size_t count) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(f.name.c_str());
  a->SetNumberOfComponents(f.components);
  if (f.components == 6) {
    static const char* names[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
    for (int c = 0; c < 6; ++c) a->SetComponentName(c, names[c]);
  }
  a->SetNumberOfTuples(static_cast<vtkIdType>(count));
  std::copy(f.values.begin(), f.values.end(), a->GetPointer(0));
  return a;
}

// `reserved` names are written by the adaptor itself and skipped here, so a data set never holds
// two arrays of one name (VTK would silently keep the last) and `si_units` lists each name once.
void add_fields(vtkDataSetAttributes* attrs, vtkStringArray* units,
                const std::vector<FieldArray>& fields, std::size_t count, const char* where,
                std::initializer_list<const char*> reserved = {}) {
  for (const auto& f : fields) {
    check_size(f, count, where);
    bool skipped = false;
    for (const char* r : reserved) skipped = skipped || f.name == r;
    if (skipped) continue;
    attrs->AddArray(to_array(f, count));
    units->InsertNextValue(f.name);
    units->InsertNextValue(f.unit);
  }
}

void add_time(vtkFieldData* fd, vtkStringArray* units, double time_s, long long cycle) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue"); // the name ParaView and VTK readers recognise as the data set's time
  t->InsertNextValue(time_s);
  fd->AddArray(t);
  vtkNew<vtkLongLongArray> c;
  c->SetName("cycle");
  c->InsertNextValue(cycle);
  fd->AddArray(c);
  units->SetName(kUnits);
  fd->AddArray(units);
}

std::vector<FieldArray> read_fields(vtkDataSetAttributes* attrs, vtkDataSet* ds,
                                    std::initializer_list<const char*> skip) {
  std::vector<FieldArray> out;
  for (int i = 0; i < attrs->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = attrs->GetArray(i);
    if (!a || !a->GetName()) continue;
    const std::string name = a->GetName();
    bool skipped = false;
    for (const char* s : skip) skipped = skipped || name == s;
    if (skipped) continue;
    FieldArray f;
    f.name = name;
    f.unit = unit_of(ds, name);
    f.components = a->GetNumberOfComponents();
    const vtkIdType n = a->GetNumberOfTuples();
    f.values.resize(static_cast<std::size_t>(n) * f.components);
    for (vtkIdType t = 0; t < n; ++t)
      for (int c = 0; c < f.components; ++c)
        f.values[static_cast<std::size_t>(t) * f.components + c] = a->GetComponent(t, c);
    out.push_back(std::move(f));
  }
  return out;
}

vtkSmartPointer<vtkPoints> shell_points(const ShellFrame& shell) {
  const std::size_t n = shell.x.size();
  if (shell.y.size() != n || shell.z.size() != n)
    throw std::invalid_argument("vtk adaptor: shell x, y, z sizes differ");
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i)
    pts->SetPoint(static_cast<vtkIdType>(i), shell.x[i], shell.y[i], shell.z[i]);
  return pts;
}

void check_shell(const ShellFrame& shell) {
  const auto n = static_cast<int>(shell.x.size());
  if (!shell.eroded.empty() && shell.eroded.size() != shell.quads.size())
    throw std::invalid_argument("vtk adaptor: shell eroded flags and quads sizes differ");
  for (const auto& q : shell.quads)
    for (int v : q)
      if (v < 0 || v >= n) throw std::invalid_argument("vtk adaptor: quad node index out of range");
}

} // namespace

std::string unit_of(vtkDataSet* ds, const std::string& name) {
  auto* units = vtkStringArray::SafeDownCast(ds->GetFieldData()->GetAbstractArray(kUnits));
  if (!units) return {};
  for (vtkIdType i = 0; i + 1 < units->GetNumberOfValues(); i += 2)
    if (units->GetValue(i) == name) return units->GetValue(i + 1);
  return {};
}

vtkSmartPointer<vtkUnstructuredGrid> shell_to_vtk(const ShellFrame& shell, double time_s,
                                                  long long cycle) {
  check_shell(shell);
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(shell_points(shell));
  const std::size_t ne = shell.quads.size();
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(ne), static_cast<vtkIdType>(4 * ne));
  for (const auto& q : shell.quads) {
    const vtkIdType ids[4] = {q[0], q[1], q[2], q[3]};
    cells->InsertNextCell(4, ids);
  }
  ug->SetCells(VTK_QUAD, cells);

  vtkNew<vtkStringArray> units;
  add_fields(ug->GetPointData(), units, shell.point_fields, shell.x.size(), "shell point");
  // The shell solver also reports `eroded` as a double field; the uint8 array built from
  // shell.eroded below is the one written (docs/results.md).
  add_fields(ug->GetCellData(), units, shell.cell_fields, ne, "shell cell",
             {"eroded", vtkDataSetAttributes::GhostArrayName()});

  vtkNew<vtkUnsignedCharArray> eroded;
  eroded->SetName("eroded");
  eroded->SetNumberOfTuples(static_cast<vtkIdType>(ne));
  // HIDDENCELL makes ParaView and VTK filters skip eroded elements without a Threshold.
  vtkNew<vtkUnsignedCharArray> ghost;
  ghost->SetName(vtkDataSetAttributes::GhostArrayName());
  ghost->SetNumberOfTuples(static_cast<vtkIdType>(ne));
  for (std::size_t e = 0; e < ne; ++e) {
    const bool gone = !shell.eroded.empty() && shell.eroded[e] != 0;
    eroded->SetValue(static_cast<vtkIdType>(e), gone ? 1 : 0);
    ghost->SetValue(static_cast<vtkIdType>(e), gone ? vtkDataSetAttributes::HIDDENCELL : 0);
  }
  ug->GetCellData()->AddArray(eroded);
  ug->GetCellData()->AddArray(ghost);
  units->InsertNextValue("eroded");
  units->InsertNextValue("1");
  add_time(ug->GetFieldData(), units, time_s, cycle);
  return ug;
}

vtkSmartPointer<vtkPolyData> shell_to_polydata(const ShellFrame& shell, bool skip_eroded) {
  check_shell(shell);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(shell_points(shell));
  const std::size_t ne = shell.quads.size();
  std::vector<vtkIdType> kept;
  kept.reserve(ne);
  for (std::size_t e = 0; e < ne; ++e)
    if (!(skip_eroded && !shell.eroded.empty() && shell.eroded[e] != 0))
      kept.push_back(static_cast<vtkIdType>(e));
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(kept.size()),
                       static_cast<vtkIdType>(4 * kept.size()));
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("element_id");
  ids->SetNumberOfTuples(static_cast<vtkIdType>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const auto& q = shell.quads[static_cast<std::size_t>(kept[k])];
    const vtkIdType v[4] = {q[0], q[1], q[2], q[3]};
    polys->InsertNextCell(4, v);
    ids->SetValue(static_cast<vtkIdType>(k), kept[k]);
  }
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(ids);

  vtkNew<vtkStringArray> units;
  add_fields(pd->GetPointData(), units, shell.point_fields, shell.x.size(), "shell point");
  for (const auto& f : shell.cell_fields) {
    check_size(f, ne, "shell cell");
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k)
      for (int c = 0; c < f.components; ++c)
        a->SetComponent(static_cast<vtkIdType>(k), c,
                        f.values[static_cast<std::size_t>(kept[k]) * f.components + c]);
    pd->GetCellData()->AddArray(a);
    units->InsertNextValue(f.name);
    units->InsertNextValue(f.unit);
  }
  units->SetName(kUnits);
  pd->GetFieldData()->AddArray(units);
  return pd;
}

vtkSmartPointer<vtkImageData> grid_to_vtk(const GridFrame& grid, double time_s, long long cycle) {
  for (int a = 0; a < 3; ++a)
    if (grid.cells[a] < 1) throw std::invalid_argument("vtk adaptor: grid has no cells");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.cells[0] + 1, grid.cells[1] + 1, grid.cells[2] + 1);
  image->SetOrigin(grid.origin.data());
  image->SetSpacing(grid.spacing.data());
  const std::size_t nc = static_cast<std::size_t>(grid.cells[0]) * grid.cells[1] * grid.cells[2];
  const std::size_t np =
      static_cast<std::size_t>(grid.cells[0] + 1) * (grid.cells[1] + 1) * (grid.cells[2] + 1);
  vtkNew<vtkStringArray> units;
  add_fields(image->GetCellData(), units, grid.cell_fields, nc, "grid cell");
  add_fields(image->GetPointData(), units, grid.point_fields, np, "grid point");
  add_time(image->GetFieldData(), units, time_s, cycle);
  return image;
}

ShellFrame shell_from_vtk(vtkUnstructuredGrid* ug) {
  ShellFrame s;
  const vtkIdType np = ug->GetNumberOfPoints();
  s.x.resize(np);
  s.y.resize(np);
  s.z.resize(np);
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    ug->GetPoint(i, p);
    s.x[i] = p[0];
    s.y[i] = p[1];
    s.z[i] = p[2];
  }
  const vtkIdType nc = ug->GetNumberOfCells();
  s.quads.resize(nc);
  for (vtkIdType c = 0; c < nc; ++c) {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    ug->GetCellPoints(c, n, pts);
    if (n != 4)
      throw std::runtime_error("shell frame: cell " + std::to_string(c) + " is not a quad");
    for (int k = 0; k < 4; ++k) s.quads[c][k] = static_cast<int>(pts[k]);
  }
  s.eroded.assign(nc, 0);
  if (auto* er = ug->GetCellData()->GetArray("eroded"))
    for (vtkIdType c = 0; c < nc; ++c) s.eroded[c] = er->GetComponent(c, 0) != 0 ? 1 : 0;
  s.point_fields = read_fields(ug->GetPointData(), ug, {});
  s.cell_fields =
      read_fields(ug->GetCellData(), ug, {"eroded", vtkDataSetAttributes::GhostArrayName()});
  return s;
}

GridFrame grid_from_vtk(vtkImageData* image) {
  GridFrame g;
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a) {
    g.cells[a] = dims[a] - 1;
    g.origin[a] = image->GetOrigin()[a];
    g.spacing[a] = image->GetSpacing()[a];
  }
  g.cell_fields = read_fields(image->GetCellData(), image, {});
  g.point_fields = read_fields(image->GetPointData(), image, {});
  return g;
}

} // namespace si::io
