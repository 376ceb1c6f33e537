#include "io/results/field_line.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace si::io {
namespace {

std::string column_name(const FieldArray& f, int component) {
  static const char* v3[] = {"x", "y", "z"};
  static const char* t6[] = {"xx", "yy", "zz", "xy", "yz", "zx"};
  if (f.components == 1) return f.name;
  if (component < 0) return f.name + "_mag";
  if (f.components == 3) return f.name + "_" + v3[component];
  if (f.components == 6) return f.name + "_" + t6[component];
  return f.name + "_" + std::to_string(component);
}

// The selected component (or the magnitude) of tuple t.
double tuple_value(const FieldArray& f, std::size_t t, int component) {
  const double* v = &f.values[t * f.components];
  if (f.components == 1) return v[0];
  if (component >= 0) return v[component];
  double s = 0;
  for (int c = 0; c < f.components; ++c) s += v[c] * v[c];
  return std::sqrt(s);
}

} // namespace

History LineProfile::to_history() const {
  History h;
  for (const char* c : {"arc", "x", "y", "z"}) h.add_column(c, "m");
  h.add_column(column, unit);
  h.add_column("valid", "1");
  for (std::size_t i = 0; i < arc_m.size(); ++i)
    h.append({arc_m[i], x_m[i], y_m[i], z_m[i], value[i], static_cast<double>(valid[i])});
  return h;
}

LineProfile sample_line(const GridFrame& g, const std::array<double, 3>& p0,
                        const std::array<double, 3>& p1, int samples, const std::string& field,
                        int component, const std::string& source) {
  if (samples < 2)
    throw InputError(source, 0, "--samples",
                     "need at least 2 samples, got " + std::to_string(samples));
  const FieldArray* f = find_field(g.cell_fields, field);
  const bool point = f == nullptr;
  if (point) f = find_field(g.point_fields, field);
  if (f == nullptr) {
    std::string names;
    for (const auto* list : {&g.cell_fields, &g.point_fields})
      for (const auto& a : *list) names += (names.empty() ? "" : ", ") + a.name;
    throw InputError(source, 0, "--field",
                     "the Euler grid has no field '" + field + "' (it has: " + names + ")");
  }
  if (component >= f->components || (f->components == 1 && component > 0))
    throw InputError(source, 0, "--component",
                     "field '" + field + "' has " + std::to_string(f->components) +
                         " component(s); got " + std::to_string(component));
  LineProfile p;
  p.field = field, p.unit = f->unit, p.component = f->components == 1 ? -1 : component;
  p.column = column_name(*f, p.component);
  p.point_field = point;
  const double len =
      std::sqrt((p1[0] - p0[0]) * (p1[0] - p0[0]) + (p1[1] - p0[1]) * (p1[1] - p0[1]) +
                (p1[2] - p0[2]) * (p1[2] - p0[2]));
  const auto n = g.cells;
  for (int s = 0; s < samples; ++s) {
    const double a = static_cast<double>(s) / (samples - 1);
    double x[3], r[3]; // position and its grid coordinate (in cells from the origin)
    bool inside = true;
    for (int d = 0; d < 3; ++d) {
      x[d] = p0[d] + a * (p1[d] - p0[d]);
      r[d] = (x[d] - g.origin[d]) / g.spacing[d];
      inside = inside && r[d] >= 0.0 && r[d] <= n[d];
    }
    double v = 0.0;
    if (inside && !point) {
      // The cell holding the point (the upper face belongs to the last cell).
      std::size_t idx[3];
      for (int d = 0; d < 3; ++d)
        idx[d] = static_cast<std::size_t>(std::min(static_cast<int>(r[d]), n[d] - 1));
      v = tuple_value(*f, idx[0] + n[0] * (idx[1] + static_cast<std::size_t>(n[1]) * idx[2]),
                      component);
    } else if (inside) {
      // Trilinear over the nodes of the cell holding the point.
      int i0[3];
      double w[3];
      for (int d = 0; d < 3; ++d) {
        i0[d] = std::min(static_cast<int>(r[d]), n[d] - 1);
        w[d] = r[d] - i0[d];
      }
      // Interpolate the whole tuple, then take the component or magnitude (as ParaView does).
      const std::size_t nx = n[0] + 1, ny = n[1] + 1;
      FieldArray t{f->name, f->unit, f->components, std::vector<double>(f->components, 0.0)};
      for (int c = 0; c < 8; ++c) {
        const int b[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
        const double wt =
            (b[0] ? w[0] : 1 - w[0]) * (b[1] ? w[1] : 1 - w[1]) * (b[2] ? w[2] : 1 - w[2]);
        const std::size_t node =
            (i0[0] + b[0]) + nx * ((i0[1] + b[1]) + ny * static_cast<std::size_t>(i0[2] + b[2]));
        for (int q = 0; q < f->components; ++q)
          t.values[q] += wt * f->values[node * f->components + q];
      }
      v = tuple_value(t, 0, component);
    }
    p.arc_m.push_back(a * len);
    p.x_m.push_back(x[0]), p.y_m.push_back(x[1]), p.z_m.push_back(x[2]);
    p.value.push_back(v);
    p.valid.push_back(inside ? 1 : 0);
  }
  return p;
}

} // namespace si::io
