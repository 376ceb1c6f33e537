#pragma once
// Checkpoints of a run (docs/results.md, "Checkpoints"): the case it is a checkpoint of, the
// loop's next output time, the wall time so far, the frames written, the histories, then the
// run's own state (Run::write_state: solver snapshots, accumulators). A restart reads them back
// in the same order and goes on bitwise as the uninterrupted run would.
#include "io/results/checkpoint.hpp"
#include "io/results/results_writer.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace si::driver {

class Run;

/// The checkpoint of a run folder, and the one before it (kept when a new one is written).
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

/// Where a restarted run goes on from.
struct Resume {
  double next_out_s = 0;
  std::vector<io::PvdEntry> entries; ///< the frames written before
  std::size_t frames = 0;
};

/// Writes `run` (and the frames `writer` wrote, if any) to `file` atomically; the previous file
/// is kept as `file`.prev. `case_text`: case_to_toml of the case.
void write_checkpoint(const std::filesystem::path& file, const std::string& case_text, Run& run,
                      double next_out_s, double wall_s, const io::ResultWriter* writer);

/// Reads the checkpoint `r` opened into `run` (built from the same case). io::CheckpointError
/// when the file is of another version, damaged, or of another case than `case_text`.
Resume read_checkpoint(io::CheckpointReader& r, const std::string& case_text, Run& run);

} // namespace si::driver
