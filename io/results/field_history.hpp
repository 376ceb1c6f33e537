#pragma once
// Time history of one shell element or node across the frames of a run (LS-PrePost's "history"
// of a picked element): the value of a cell or point field at every output time.
#include "core/frame.hpp"
#include "core/history.hpp"
#include "io/results/results_reader.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace si::io {

enum class Entity { element, node }; ///< element = shell cell field, node = shell point field

struct FieldHistory {
  Entity entity = Entity::element;
  long long id = 0;   ///< 0-based element or node index (the `element_id` the renderer picks)
  std::string field;  ///< frame array name
  std::string unit;   ///< the array's unit ("1" for nondimensional)
  int component = -1; ///< -1 = the scalar itself or the vector's magnitude
  std::string column; ///< CSV column name: field, field_x / _xx ..., or field_mag
  std::vector<double> time_s, value;

  /// Two columns: `time [s]` and `<column> [<unit>]` (write with io::write_history_csv).
  History to_history() const;
};

/// Value of `field` at element/node `id` of `shell`. Bad field, id or component -> si::InputError
/// naming `source` (the frame file) and, for an unknown field, the fields of that kind present.
double field_value(const ShellFrame& shell, Entity entity, long long id, const std::string& field,
                   int component, const std::string& source = "");

/// The history over frames already in memory (the app); frames without a shell are skipped.
FieldHistory field_history(const std::vector<const Frame*>& frames, Entity entity, long long id,
                           const std::string& field, int component = -1);

/// The history over every frame of results.pvd. Reads only the shell files (a run's Euler grids
/// are far larger). A run without shell frames (rigid plate) -> si::InputError.
FieldHistory field_history(const ResultReader& reader, Entity entity, long long id,
                           const std::string& field, int component = -1);

} // namespace si::io
