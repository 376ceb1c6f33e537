#pragma once
// What a run will need, estimated from the case before anything is meshed, allocated or written,
// and the check against what the machine has (issue 13: a case that cannot fit is refused).
#include "core/case.hpp"

#include <cstdint>
#include <filesystem>

namespace si::driver {

struct ResourceEstimate {
  std::uint64_t cells = 0;               ///< Euler cells
  std::uint64_t shells = 0;              ///< shell elements (0 for a rigid plate)
  std::uint64_t coupling_points = 0;     ///< penalty points (automatic count)
  std::uint64_t frames = 0;              ///< frames on disk (0 when frames are off)
  double memory_bytes = 0;               ///< resident memory, upper estimate
  double disk_bytes = 0;                 ///< frames and histories, upper estimate
  double dt_euler_s = 0, dt_shell_s = 0; ///< stable steps at the start (0: no shell)
  double sound_speed_m_s = 0;            ///< the gelatin's, from its EOS and density
  double cycles = 0;                     ///< to the end time (the momentum rule: its latest end)
  double seconds_1thread = 0;            ///< wall time on one thread, from the measured rates
};

/// Measured single-thread throughput (docs/performance.md), grid cell-cycles per second: the
/// rigid-plate run (wilbeck_117: 3.65 M) and the coupled one, shells and coupling included
/// (plate_154 1.74 M, plate_154_coarse 1.63 M, halfring_center_134_coarse 1.60 M).
inline constexpr double kRigidCellCyclesPerS = 3.6e6, kCoupledCellCyclesPerS = 1.7e6;

/// Per-item costs behind the estimate, measured on this build (docs/performance.md, "Memory"):
/// resident 160 MB at 64,061 cells and 414 MB at 494,816 (rigid plate, 2.5 and 5 mm), 243 MB for
/// the paper's plate (184,512 cells, 10,000 shells) and 302 MB at 40,000 shells; frames of
/// 12 B a cell and 276 B a shell (zlib), rounded up; the per-point strains (strain_ip<k>,
/// 2026-12-17) made a shell frame 1.51 x larger (plate_154_coarse, frame 10: 110,508 -> 166,940 B).
/// Limits on the stepping the estimate foresees: a coupled cycle takes ceil(dt_shell / dt_euler)
/// Euler sub-steps (a gelatin sound speed a million times too high made that 1e6 per cycle: the
/// run never ends); a run to its end takes `cycles`. Both are far above every real case (the
/// shipped cases: one sub-step, the shell step being 0.15-0.43 of the Euler step, and at most
/// 4,012 cycles to their end time, softimpact info).
inline constexpr double kMaxEulerSubSteps = 1000, kMaxCycles = 1e8;

inline constexpr double kBaseBytes = 1.5e8, kBytesPerCell = 700, kBytesPerShell = 2500,
                        kBytesPerPoint = 100, kFrameBytesPerCell = 16, kFrameBytesPerShell = 460;

/// The estimate for `c`; InputError for a grid outside its limits (cell size, 4e8 cells).
ResourceEstimate estimate_resources(const Case& c);

/// Memory the kernel can give now (/proc/meminfo MemAvailable), bytes; +infinity if unknown.
double available_memory_bytes();

/// Throws InputError (the case file, the key to change, the estimate and the limit) when the
/// estimate exceeds `memory_bytes` or `disk_bytes`, or the stepping limits above. Call it before
/// the run folder is made.
void check_resources(const Case& c, const ResourceEstimate& e, double memory_bytes,
                     double disk_bytes);

/// estimate_resources + check_resources against this machine (the disk of `out_dir`, or of the
/// nearest existing parent).
void check_resources(const Case& c, const std::filesystem::path& out_dir);

} // namespace si::driver
