#pragma once
// Studio's "Export animation": the frames held, rendered off-screen with the view's options
// (fringe, colour bar, time label) into .ogv / .mp4 / .gif (si::render::MovieWriter), one camera
// and colour range for all, with a progress dialog that can cancel.
#include "core/frame.hpp"
#include "io/results/frame_set.hpp"
#include "render/renderer.hpp"

#include <QString>
#include <filesystem>
#include <memory>
#include <vector>

class QProgressDialog;

namespace si::studio {

/// Renders every frame (a lazy set reads them one at a time) into `path` (the suffix picks the
/// format), advancing `progress` (range 0..2 n: n for the pass that finds the common colour range,
/// n for the frames written). Returns false when the dialog was cancelled (the partial file is
/// removed); throws std::exception on a render or encoder error (ffmpeg absent for .mp4 / .gif: the
/// message names the package).
bool write_animation(const si::io::FrameSet& frames, si::render::SceneOptions options,
                     const QString& title, const std::filesystem::path& path, int width, int height,
                     QProgressDialog& progress);

} // namespace si::studio
