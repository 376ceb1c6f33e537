#include "studio/animation_export.hpp"

#include "render/movie.hpp"

#include <QCoreApplication>
#include <QProgressDialog>
#include <algorithm>
#include <stdexcept>

namespace si::studio {

bool write_animation(const si::io::FrameSet& frames, si::render::SceneOptions o,
                     const QString& title, const std::filesystem::path& path, int width, int height,
                     QProgressDialog& progress) {
  if (frames.empty()) throw std::runtime_error("nothing to animate: no frame shown");
  const int n = static_cast<int>(frames.size());
  width &= ~1; // even: Theora and H.264 need it
  height &= ~1;
  progress.setRange(0, 2 * n);
  progress.setValue(0);
  progress.show();
  auto step = [&](int v) {
    progress.setValue(v);
    QCoreApplication::processEvents();
    return !progress.wasCanceled();
  };
  si::render::OffscreenRenderer renderer(width, height);
  o.keep_camera = true;
  if (!o.range) { // one colour range for all frames
    std::optional<std::pair<double, double>> all;
    for (int i = 0; i < n; ++i) {
      renderer.set_frame(*frames.at(static_cast<std::size_t>(i)), o);
      if (auto r = renderer.colour_range())
        all =
            all ? std::pair{std::min(all->first, r->first), std::max(all->second, r->second)} : *r;
      if (!step(i + 1)) return false;
    }
    o.range = all;
  }
  si::render::MovieWriter movie(path, width, height);
  for (int i = 0; i < n; ++i) {
    const auto frame = frames.at(static_cast<std::size_t>(i));
    const auto& f = *frame;
    const QString t = QString("t = %1 ms").arg(f.time * 1e3, 0, 'f', 3);
    o.title = (title.isEmpty() ? t : title + "  " + t).toStdString();
    renderer.set_frame(f, o);
    movie.add(renderer.render());
    if (!step(n + i + 1)) {
      movie.finish();
      std::filesystem::remove(path);
      return false;
    }
  }
  movie.finish();
  return true;
}

} // namespace si::studio
