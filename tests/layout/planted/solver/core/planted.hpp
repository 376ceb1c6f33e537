#pragma once
// Planted violation for the include check (never compiled): the solver must not include VTK.
#include <vector>
#include <vtkActor.h>
