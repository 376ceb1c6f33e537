#include "studio/render_view.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

namespace si::studio {

RenderView::RenderView(QWidget* parent) : QWidget(parent) {
  setObjectName("renderView");
  setMinimumSize(160, 120);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

RenderView::~RenderView() = default;

QSize RenderView::pixel_size() const {
  const double dpr = devicePixelRatioF();
  return {std::max(1, static_cast<int>(std::lround(width() * dpr))),
          std::max(1, static_cast<int>(std::lround(height() * dpr)))};
}

si::render::OffscreenRenderer& RenderView::renderer() {
  // Created on first use: the VTK window needs the X display, not the widget's GL context.
  if (!renderer_) {
    const QSize s = pixel_size();
    renderer_ = std::make_unique<si::render::OffscreenRenderer>(s.width(), s.height());
  }
  return *renderer_;
}

void RenderView::set_frame(std::shared_ptr<const si::Frame> frame,
                           const si::render::SceneOptions& options) {
  const bool first = !frame_ && frame;
  frame_ = std::move(frame);
  options_ = options;
  if (frame_) {
    renderer().set_frame(*frame_, options_);
    if (first) renderer().reset_camera();
  }
  rerender();
}

void RenderView::set_options(const si::render::SceneOptions& options) {
  set_frame(frame_, options);
}

void RenderView::reset_camera() {
  if (!frame_) return;
  renderer().reset_camera();
  rerender();
}

void RenderView::rerender() {
  if (!frame_) {
    image_ = QImage();
    update();
    return;
  }
  const si::render::Image img = renderer().render();
  // Deep copy: the renderer reuses its buffer.
  image_ =
      QImage(img.rgba.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888).copy();
  image_.setDevicePixelRatio(devicePixelRatioF());
  update();
  emit rendered();
}

si::render::Image RenderView::render_image(int width, int height) {
  if (!frame_) throw std::runtime_error("nothing to render: no frame shown");
  si::render::OffscreenRenderer off(width, height);
  off.set_frame(*frame_, options_);
  off.reset_camera();
  return off.render();
}

std::array<int, 4> RenderView::colour_bar_box() const {
  return renderer_ ? renderer_->colour_bar_box() : std::array<int, 4>{0, 0, 0, 0};
}

std::optional<std::pair<double, double>> RenderView::colour_range() const {
  return renderer_ && frame_ ? renderer_->colour_range() : std::nullopt;
}

std::optional<std::array<double, 6>> RenderView::shell_bounds() const {
  return renderer_ && frame_ ? renderer_->shell_bounds() : std::nullopt;
}

std::optional<int> RenderView::pick(int x, int y) {
  if (!frame_) return std::nullopt;
  const double dpr = devicePixelRatioF();
  return renderer().pick_element(static_cast<int>(x * dpr), static_cast<int>(y * dpr));
}

std::optional<si::render::PickResult> RenderView::pick_at(int x, int y) {
  if (!frame_) return std::nullopt;
  const double dpr = devicePixelRatioF();
  return renderer().pick(static_cast<int>(x * dpr), static_cast<int>(y * dpr));
}

std::array<double, 3> RenderView::world_point(int x, int y) {
  const double dpr = devicePixelRatioF();
  return renderer().world_point(static_cast<int>(x * dpr), static_cast<int>(y * dpr));
}

QPointF RenderView::project(const std::array<double, 3>& p) {
  const auto d = renderer().project(p);
  const double dpr = devicePixelRatioF();
  return {d[0] / dpr, d[1] / dpr};
}

void RenderView::rotate_by(double azimuth_deg, double elevation_deg) {
  if (!frame_) return;
  renderer().rotate(azimuth_deg, elevation_deg);
  rerender();
}

void RenderView::zoom_by(double factor) {
  if (!frame_) return;
  renderer().zoom(factor);
  rerender();
}

void RenderView::pan_by(double dx_pixels, double dy_pixels) {
  if (!frame_) return;
  renderer().pan(dx_pixels, dy_pixels);
  rerender();
}

void RenderView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if (image_.isNull()) {
    p.fillRect(rect(), QColor(82, 87, 110));
    p.setPen(Qt::white);
    p.drawText(rect(), Qt::AlignCenter, tr("No result yet: run a case or open a result folder"));
    return;
  }
  p.drawImage(rect(), image_);
}

void RenderView::resizeEvent(QResizeEvent*) {
  if (!renderer_) return;
  const QSize s = pixel_size();
  renderer_->resize(s.width(), s.height());
  if (frame_) rerender();
}

void RenderView::mousePressEvent(QMouseEvent* e) {
  press_ = last_ = e->position().toPoint();
  button_ = e->button();
  dragged_ = false;
}

void RenderView::mouseMoveEvent(QMouseEvent* e) {
  if (button_ == Qt::NoButton) return;
  const QPoint pos = e->position().toPoint();
  const QPoint d = pos - last_;
  last_ = pos;
  if ((pos - press_).manhattanLength() > 3) dragged_ = true;
  if (!dragged_ || (line_mode_ && button_ == Qt::LeftButton)) return;
  // 0.4 degree per pixel: a drag across a 640-pixel view turns the model about a full half turn.
  if (button_ == Qt::LeftButton)
    rotate_by(-0.4 * d.x(), 0.4 * d.y());
  else
    pan_by(d.x() * devicePixelRatioF(), d.y() * devicePixelRatioF());
}

void RenderView::mouseReleaseEvent(QMouseEvent* e) {
  const QPoint at = e->position().toPoint();
  if (line_mode_ && dragged_ && button_ == Qt::LeftButton && frame_) {
    emit line_drawn(world_point(press_.x(), press_.y()), world_point(at.x(), at.y()));
  } else if (!dragged_ && button_ == Qt::LeftButton) {
    if (const auto r = pick_at(at.x(), at.y())) {
      emit element_picked(r->element);
      emit picked(*r);
    }
  }
  button_ = Qt::NoButton;
}

void RenderView::wheelEvent(QWheelEvent* e) {
  // One wheel notch (120 units) zooms by 10 %.
  zoom_by(std::pow(1.1, e->angleDelta().y() / 120.0));
  e->accept();
}

} // namespace si::studio
