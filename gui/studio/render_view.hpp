#pragma once
// The 3-D view: a plain QWidget that paints the RGBA pixels of si::render::OffscreenRenderer.
// Debian's VTK 9.1 has no Qt6 widget, and a QOpenGLWidget hosting vtkGenericOpenGLRenderWindow
// renders black under Xvfb/llvmpipe; an off-screen VTK window drawn as an image works everywhere
// and gives the same pixels as `softimpact render`. Left drag rotates, right or middle drag pans,
// the wheel zooms, a click picks the shell element under the cursor.
#include "core/frame.hpp"
#include "render/renderer.hpp"

#include <QImage>
#include <QWidget>
#include <memory>

namespace si::studio {

class RenderView : public QWidget {
  Q_OBJECT
public:
  explicit RenderView(QWidget* parent = nullptr);
  ~RenderView() override;

  /// Shows `frame` (kept alive by the view); nullptr shows the placeholder.
  void set_frame(std::shared_ptr<const si::Frame> frame, const si::render::SceneOptions& options);
  void set_options(const si::render::SceneOptions& options);
  const si::render::SceneOptions& options() const { return options_; }
  std::shared_ptr<const si::Frame> frame() const { return frame_; }
  void reset_camera();
  /// The last rendered image (what the widget paints), device pixels.
  const QImage& image() const { return image_; }
  /// Renders `frame_` off-screen at the given size, independent of the widget (PNG export).
  si::render::Image render_image(int width, int height);
  /// Colour bar box in image pixels (x0, y0, x1, y1; top-left origin).
  std::array<int, 4> colour_bar_box() const;
  /// Range of the colour map drawn (nullopt: no fringe or nothing rendered yet).
  std::optional<std::pair<double, double>> colour_range() const;
  /// Bounds of the drawn shell (deformation scale applied), m.
  std::optional<std::array<double, 6>> shell_bounds() const;
  /// Element under widget pixel (x, y), if any.
  std::optional<int> pick(int x, int y);
  /// Element and nearest node under widget pixel (x, y), if any.
  std::optional<si::render::PickResult> pick_at(int x, int y);
  /// World point under widget pixel (x, y): on the section plane in the section view, else on
  /// the plane through the focal point facing the camera.
  std::array<double, 3> world_point(int x, int y);
  /// Widget pixel where world point `p` is drawn.
  QPointF project(const std::array<double, 3>& p);
  /// Line mode: a left drag draws a probe line (line_drawn) instead of rotating.
  void set_line_mode(bool on) { line_mode_ = on; }
  bool line_mode() const { return line_mode_; }

  // Camera moves, as the mouse does them (public so tests and scripts can drive the view).
  void rotate_by(double azimuth_deg, double elevation_deg);
  void zoom_by(double factor);
  void pan_by(double dx_pixels, double dy_pixels);

  QSize sizeHint() const override { return {640, 480}; }

signals:
  void element_picked(int element);
  void picked(si::render::PickResult result);
  /// A line drawn in line mode, end points in m (on the plane world_point uses).
  void line_drawn(std::array<double, 3> from, std::array<double, 3> to);
  void rendered();

protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

private:
  si::render::OffscreenRenderer& renderer();
  void rerender();
  QSize pixel_size() const;

  std::unique_ptr<si::render::OffscreenRenderer> renderer_;
  std::shared_ptr<const si::Frame> frame_;
  si::render::SceneOptions options_;
  QImage image_;
  QPoint press_, last_;
  Qt::MouseButton button_ = Qt::NoButton;
  bool dragged_ = false;
  bool line_mode_ = false;
};

} // namespace si::studio
