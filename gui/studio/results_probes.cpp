// Pick and probe in the results view: a click plots the history of the current fringe at the
// picked element or node, a probe line (typed, or drawn on the view) plots a grid field along it
// through si::io::sample_line (the CLI's `softimpact line`), and a clip plane cuts the scene.
#include "studio/render_view.hpp"
#include "studio/results_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace si::studio {
namespace {

/// "x, y, z" in mm -> m; nullopt when it is not three numbers.
std::optional<std::array<double, 3>> parse_mm(const QString& text) {
  const QStringList parts = text.split(',', Qt::SkipEmptyParts);
  if (parts.size() != 3) return std::nullopt;
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i) {
    bool ok = false;
    p[static_cast<std::size_t>(i)] = parts[i].trimmed().toDouble(&ok) * 1e-3;
    if (!ok) return std::nullopt;
  }
  return p;
}

QString format_mm(const std::array<double, 3>& p) {
  return QString("%1, %2, %3")
      .arg(p[0] * 1e3, 0, 'f', 1)
      .arg(p[1] * 1e3, 0, 'f', 1)
      .arg(p[2] * 1e3, 0, 'f', 1);
}

} // namespace

QHBoxLayout* ResultsPanel::probe_row() {
  auto* row = new QHBoxLayout();
  clip_on_ = new QCheckBox(tr("Clip"), this);
  clip_on_->setObjectName("clipOn");
  clip_on_->setToolTip(tr("cut the scene with a plane normal to an axis; the side the normal "
                          "points to stays"));
  clip_axis_ = new QComboBox(this);
  clip_axis_->setObjectName("clipAxis");
  clip_axis_->addItems({"x", "y", "z"});
  clip_pos_ = new QDoubleSpinBox(this);
  clip_pos_->setObjectName("clipPosition");
  clip_pos_->setRange(-1e4, 1e4);
  clip_pos_->setDecimals(1);
  clip_pos_->setSuffix(" mm");
  clip_pos_->setKeyboardTracking(false);
  clip_flip_ = new QCheckBox(tr("flip"), this);
  clip_flip_->setObjectName("clipFlip");
  line_from_ = new QLineEdit(this);
  line_from_->setObjectName("lineFrom");
  line_to_ = new QLineEdit(this);
  line_to_->setObjectName("lineTo");
  for (auto* e : {line_from_, line_to_}) {
    e->setPlaceholderText("x, y, z mm");
    e->setMinimumWidth(110);
  }
  line_field_ = new QComboBox(this);
  line_field_->setObjectName("lineField");
  line_draw_ = new QToolButton(this);
  line_draw_->setObjectName("lineDraw");
  line_draw_->setText(tr("Draw"));
  line_draw_->setCheckable(true);
  line_draw_->setToolTip(tr("drag on the view to draw the line (on the cut plane in the section "
                            "view)"));
  line_plot_ = new QPushButton(tr("Plot along line"), this);
  line_plot_->setObjectName("linePlot");
  row->addWidget(clip_on_);
  row->addWidget(clip_axis_);
  row->addWidget(clip_pos_);
  row->addWidget(clip_flip_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Line:"), this));
  row->addWidget(line_from_, 1);
  row->addWidget(new QLabel(tr("to"), this));
  row->addWidget(line_to_, 1);
  row->addWidget(line_field_);
  row->addWidget(line_draw_);
  row->addWidget(line_plot_);
  return row;
}

void ResultsPanel::connect_probes() {
  connect(clip_on_, &QCheckBox::toggled, this, [this] { show_current(); });
  connect(clip_flip_, &QCheckBox::toggled, this, [this] { show_current(); });
  connect(clip_axis_, &QComboBox::currentIndexChanged, this, [this] { show_current(); });
  connect(clip_pos_, &QDoubleSpinBox::valueChanged, this, [this] { show_current(); });
  connect(line_draw_, &QToolButton::toggled, view_, &RenderView::set_line_mode);
  connect(line_plot_, &QPushButton::clicked, this, [this] {
    const auto a = parse_mm(line_from_->text()), b = parse_mm(line_to_->text());
    if (!a || !b) {
      emit line_failed(tr("the line's ends are 'x, y, z' in mm"));
      return;
    }
    set_line({*a, *b}); // drawn and plotted (show_current -> time_changed)
  });
  connect(view_, &RenderView::line_drawn, this,
          [this](std::array<double, 3> a, std::array<double, 3> b) {
            set_line({a, b});
          });
  connect(view_, &RenderView::picked, this, [this](si::render::PickResult r) { on_pick(r); });
  connect(this, &ResultsPanel::time_changed, this, [this] {
    if (line_) plot_line(); // the profile follows the frame shown
  });
}

void ResultsPanel::refresh_line_fields() {
  const QString keep = line_field_->currentText();
  const QSignalBlocker b(line_field_);
  line_field_->clear();
  if (const auto f = reference_frame(true); f && f->grid) {
    for (const auto& c : f->grid->cell_fields) line_field_->addItem(QString::fromStdString(c.name));
    for (const auto& c : f->grid->point_fields)
      line_field_->addItem(QString::fromStdString(c.name));
    // The default line: the impact axis through the grid, top to bottom (the CLI's example).
    if (!line_ && line_from_->text().isEmpty()) {
      const auto& g = *f->grid;
      std::array<double, 3> lo{}, hi{};
      for (std::size_t d = 0; d < 3; ++d)
        lo[d] = g.origin[d], hi[d] = g.origin[d] + g.cells[d] * g.spacing[d];
      const double x = lo[0] <= 0 && 0 <= hi[0] ? 0.0 : 0.5 * (lo[0] + hi[0]);
      const double y = lo[1] <= 0 && 0 <= hi[1] ? 0.0 : 0.5 * (lo[1] + hi[1]);
      line_from_->setText(format_mm({x, y, hi[2]}));
      line_to_->setText(format_mm({x, y, std::max(lo[2], 0.0)}));
    }
  }
  const int i = line_field_->findText(keep.isEmpty() ? "pressure" : keep);
  if (i >= 0) line_field_->setCurrentIndex(i);
  const bool any = line_field_->count() > 0;
  line_plot_->setEnabled(any);
  line_draw_->setEnabled(any);
}

void ResultsPanel::set_line(const Line& line) {
  line_ = line;
  line_from_->setText(format_mm(line[0]));
  line_to_->setText(format_mm(line[1]));
  show_current();
}

bool ResultsPanel::plot_line(int samples) {
  const int i = current_index();
  if (i < 0 || !line_) return false;
  const auto f = frames_.at(static_cast<std::size_t>(i));
  if (!f->grid) {
    emit line_failed(tr("this frame has no Euler grid"));
    return false;
  }
  try {
    const auto prof = si::io::sample_line(*f->grid, (*line_)[0], (*line_)[1], samples,
                                          line_field_->currentText().toStdString(), -1,
                                          QString("frame %1").arg(i).toStdString());
    emit line_ready(prof, f->time);
    return true;
  } catch (const std::exception& e) {
    emit line_failed(QString::fromStdString(e.what()));
    return false;
  }
}

bool ResultsPanel::point_field(const std::string& name) const {
  const auto f = reference_frame();
  if (!f || !f->shell) return false;
  for (const auto& p : f->shell->point_fields)
    if (p.name == name) return true;
  return false;
}

void ResultsPanel::on_pick(const si::render::PickResult& r) {
  const std::string field = scene_options().field;
  const bool node = !field.empty() && point_field(field);
  set_history_target(node ? si::io::Entity::node : si::io::Entity::element,
                     node ? r.node : r.element);
  if (!field.empty()) plot_history();
}

} // namespace si::studio
