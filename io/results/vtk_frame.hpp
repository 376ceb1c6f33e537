#pragma once
// Frame -> VTK adaptor (and back), the only place that knows how si::Frame maps onto VTK data sets.
// Writers, the reader and the renderer all go through it, so the array names ParaView shows are the
// FieldArray names, and a frame read back from disk equals the frame written.
//
// Conventions (docs/results.md):
//  - every FieldArray becomes a vtkDoubleArray of the same name and component count; 6-component
//    arrays get component names xx yy zz xy yz zx;
//  - the shell frame always carries an `eroded` cell array (unsigned char, 1 = deleted) and a
//    `vtkGhostType` cell array with HIDDENCELL on eroded cells, so ParaView hides them by itself;
//  - units travel in the field-data string array `si_units` (pairs: array name, unit), time in the
//    field-data arrays `TimeValue` (s) and `cycle`.
#include "core/frame.hpp"

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkPolyData;
class vtkUnstructuredGrid;
class vtkDataSet;

namespace si::io {

/// Shell frame as quads (VTK_QUAD), all point and cell fields, `eroded` and `vtkGhostType`.
vtkSmartPointer<vtkUnstructuredGrid> shell_to_vtk(const ShellFrame& shell, double time_s = 0.0,
                                                  long long cycle = 0);
/// Shell frame as polygons for rendering; eroded elements left out when `skip_eroded`. Adds a cell
/// array `element_id` (vtkIdType) with the index of each polygon's element in `shell.quads`.
vtkSmartPointer<vtkPolyData> shell_to_polydata(const ShellFrame& shell, bool skip_eroded);
/// Euler grid as image data: cells[i] + 1 points per axis, cell and point fields (x fastest).
vtkSmartPointer<vtkImageData> grid_to_vtk(const GridFrame& grid, double time_s = 0.0,
                                          long long cycle = 0);

/// Inverse of shell_to_vtk (quads only; `vtkGhostType` and `si_units` are not copied as fields).
ShellFrame shell_from_vtk(vtkUnstructuredGrid* ug);
/// Inverse of grid_to_vtk.
GridFrame grid_from_vtk(vtkImageData* image);

/// Unit of array `name` from the data set's `si_units` field data ("" when not recorded).
std::string unit_of(vtkDataSet* ds, const std::string& name);

} // namespace si::io
