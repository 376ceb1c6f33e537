#include "io/results/field_history.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/core.h>

namespace si::io {
namespace {

const char* kind_name(Entity e) {
  return e == Entity::element ? "element" : "node";
}

std::string component_suffix(int components, int component) {
  static const char* vec[] = {"x", "y", "z"};
  static const char* tensor[] = {"xx", "yy", "zz", "xy", "yz", "zx"};
  if (components == 1) return "";
  if (component < 0) return "_mag";
  if (components == 3) return std::string("_") + vec[component];
  if (components == 6) return std::string("_") + tensor[component];
  return fmt::format("_{}", component);
}

const FieldArray& find_field(const ShellFrame& s, Entity entity, const std::string& field,
                             const std::string& source) {
  const auto& list = entity == Entity::element ? s.cell_fields : s.point_fields;
  for (const auto& f : list)
    if (f.name == field) return f;
  std::string names;
  for (const auto& f : list)
    if (f.name != "eroded") names += (names.empty() ? "" : ", ") + f.name;
  throw InputError(source, 0, "--field",
                   fmt::format("no {} field '{}' (available: {})",
                               entity == Entity::element ? "element (cell)" : "node (point)", field,
                               names.empty() ? "none" : names));
}

FieldHistory start(Entity entity, long long id, const std::string& field, int component) {
  FieldHistory h;
  h.entity = entity;
  h.id = id;
  h.field = field;
  h.component = component;
  return h;
}

void append(FieldHistory& h, const ShellFrame& s, double time_s, const std::string& source) {
  const double v = field_value(s, h.entity, h.id, h.field, h.component, source);
  if (h.time_s.empty()) {
    const FieldArray& f = find_field(s, h.entity, h.field, source);
    h.unit = f.unit.empty() ? "1" : f.unit;
    h.column = h.field + component_suffix(f.components, h.component);
  }
  h.time_s.push_back(time_s);
  h.value.push_back(v);
}

} // namespace

History FieldHistory::to_history() const {
  History out;
  out.add_column("time", "s");
  out.add_column(column.empty() ? field : column, unit);
  for (std::size_t i = 0; i < time_s.size(); ++i) out.append({time_s[i], value[i]});
  return out;
}

double field_value(const ShellFrame& s, Entity entity, long long id, const std::string& field,
                   int component, const std::string& source) {
  const FieldArray& f = find_field(s, entity, field, source);
  const std::size_t count = entity == Entity::element ? s.quads.size() : s.x.size();
  const char* key = entity == Entity::element ? "--element" : "--node";
  if (id < 0 || static_cast<std::size_t>(id) >= count)
    throw InputError(source, 0, key,
                     fmt::format("{} {} is out of range: the shell has {} {}s (0..{})",
                                 kind_name(entity), id, count, kind_name(entity),
                                 count == 0 ? 0 : count - 1));
  if (component < -1 || component >= f.components || (f.components == 1 && component > 0))
    throw InputError(source, 0, "--component",
                     fmt::format("'{}' has {} component(s): use 0..{} or -1 (magnitude)", field,
                                 f.components, f.components - 1));
  const std::size_t base = static_cast<std::size_t>(id) * static_cast<std::size_t>(f.components);
  if (base + static_cast<std::size_t>(f.components) > f.values.size())
    throw InputError(source, 0, "--field", fmt::format("'{}' holds too few values", field));
  if (f.components == 1) return f.values[base];
  if (component >= 0) return f.values[base + static_cast<std::size_t>(component)];
  double sum = 0;
  for (int c = 0; c < f.components; ++c) sum += f.values[base + c] * f.values[base + c];
  return std::sqrt(sum);
}

FieldHistory field_history(const std::vector<const Frame*>& frames, Entity entity, long long id,
                           const std::string& field, int component) {
  FieldHistory h = start(entity, id, field, component);
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i] && frames[i]->shell)
      append(h, *frames[i]->shell, frames[i]->time, fmt::format("frame {}", i));
  return h;
}

FieldHistory field_history(const ResultReader& reader, Entity entity, long long id,
                           const std::string& field, int component) {
  FieldHistory h = start(entity, id, field, component);
  for (std::size_t i = 0; i < reader.frames().size(); ++i) {
    const FrameEntry& e = reader.frames()[i];
    if (e.shell_file.empty()) continue;
    append(h, reader.load_shell(i), e.time_s, (reader.directory() / e.shell_file).string());
  }
  if (h.time_s.empty())
    throw InputError((reader.directory() / "results.pvd").string(), 0, "",
                     "the run has no shell frames (a rigid-plate run has no elements or nodes)");
  return h;
}

} // namespace si::io
