#pragma once
// Where the shipped data (materials/, cases/, reference/) lives, found at run time so that an
// installed or relocated binary never looks into the machine's source tree.
#include <filesystem>

namespace si::io {

/// The data folder: $SI_DATA_DIR when set (it must hold materials/), otherwise the first
/// `share/softimpact` with a materials/ folder in the executable's folder or one of its four
/// parents (installed: <prefix>/bin/softimpact -> <prefix>/share/softimpact; built: the build
/// folder's share/softimpact, a link to the source tree's resources/ made at configure time).
/// Throws FileError naming what was tried.
std::filesystem::path data_dir();

} // namespace si::io
