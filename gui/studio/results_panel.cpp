#include "studio/results_panel.hpp"

#include "studio/render_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace si::studio {

std::vector<Fringe> fringes_of(const si::Frame& frame) {
  std::vector<Fringe> out;
  if (!frame.shell) return out;
  const auto& s = *frame.shell;
  auto cell = [&](const std::string& n) -> const si::FieldArray* {
    for (const auto& f : s.cell_fields)
      if (f.name == n) return &f;
    return nullptr;
  };
  auto point = [&](const std::string& n) -> const si::FieldArray* {
    for (const auto& f : s.point_fields)
      if (f.name == n) return &f;
    return nullptr;
  };
  std::vector<std::string> used;
  auto add = [&](const si::FieldArray* f, const QString& label, int comp = -1) {
    if (!f) return;
    out.push_back({label, f->name, comp});
    used.push_back(f->name);
  };
  // Preferred order first, then whatever else the frame carries. Names follow the shell solver:
  // damage_a/b/s (fabric directions a, b and shear, mean over the plies), damage_<d>_ip<k> (ply
  // k), failed_layers, N_* / M_* / Q_* stress resultants, displacement.
  auto is_ply = [](const std::string& n) { return n.find("_ip") != std::string::npos; };
  add(cell("damage_mean"), "Damage, mean");
  for (const char* d : {"a", "b", "s"})
    add(cell(std::string("damage_") + d),
        QString("Damage %1 (ply mean)").arg(d[0] == 's' ? QString("shear") : QString(d)));
  for (const auto& f : s.cell_fields)
    if (f.name.rfind("damage_", 0) == 0 && !is_ply(f.name) &&
        std::find(used.begin(), used.end(), f.name) == used.end())
      add(&f, QString("Damage %1").arg(QString::fromStdString(f.name.substr(7))));
  add(cell("failed_layers"), "Failed layers");
  if (const auto* d = point("displacement")) {
    out.push_back({"Out-of-plane displacement (z)", d->name, 2});
    out.push_back({"Displacement magnitude", d->name, -1});
    used.push_back(d->name);
  }
  for (const auto& f : s.cell_fields) {
    const bool resultant = f.name.size() > 2 && f.name[1] == '_' &&
                           (f.name[0] == 'N' || f.name[0] == 'M' || f.name[0] == 'Q');
    if (resultant || f.name.find("mises") != std::string::npos ||
        f.name.find("stress") != std::string::npos)
      add(&f, QString("Stress %1 %2 [%3]")
                  .arg(resultant ? "resultant" : "")
                  .arg(QString::fromStdString(f.name), QString::fromStdString(f.unit))
                  .simplified());
  }
  for (const auto& f : s.cell_fields)
    if (f.name.rfind("damage_", 0) == 0 && is_ply(f.name))
      add(&f, QString("Damage %1")
                  .arg(QString::fromStdString(f.name.substr(7)))
                  .replace("_ip", ", ply "));
  auto unused = [&](const std::string& n) {
    return n != "eroded" && n != "element_id" &&
           std::find(used.begin(), used.end(), n) == used.end();
  };
  for (const auto& f : s.cell_fields)
    if (unused(f.name)) out.push_back({QString::fromStdString(f.name), f.name, -1});
  for (const auto& f : s.point_fields)
    if (unused(f.name)) out.push_back({QString::fromStdString(f.name), f.name, -1});
  return out;
}

namespace {

QDoubleSpinBox* number_box(QWidget* parent, const char* name, double lo, double hi, int decimals) {
  auto* b = new QDoubleSpinBox(parent);
  b->setObjectName(name);
  b->setRange(lo, hi);
  b->setDecimals(decimals);
  b->setKeyboardTracking(false); // redraw when the number is complete, not per keystroke
  return b;
}

/// Fringe range (auto = the renderer's default: 0..1 for damage, else the frame's range) and
/// deformation scale, as in LS-PrePost's fringe-range and deformation-scale dialogs.
QHBoxLayout* post_row(QWidget* parent, QCheckBox*& range_auto, QDoubleSpinBox*& range_min,
                      QDoubleSpinBox*& range_max, QDoubleSpinBox*& deform) {
  auto* post = new QHBoxLayout();
  range_auto = new QCheckBox(ResultsPanel::tr("Auto range"), parent);
  range_auto->setObjectName("rangeAuto");
  range_auto->setChecked(true);
  range_min = number_box(parent, "rangeMin", -1e12, 1e12, 6);
  range_max = number_box(parent, "rangeMax", -1e12, 1e12, 6);
  range_max->setValue(1.0);
  range_min->setEnabled(false);
  range_max->setEnabled(false);
  deform = number_box(parent, "deformScale", 0.0, 1000.0, 2);
  deform->setValue(1.0);
  deform->setSingleStep(1.0);
  deform->setToolTip(ResultsPanel::tr("Shell drawn at X0 + scale x displacement (0: undeformed)"));
  post->addWidget(range_auto);
  post->addWidget(new QLabel(ResultsPanel::tr("min"), parent));
  post->addWidget(range_min, 1);
  post->addWidget(new QLabel(ResultsPanel::tr("max"), parent));
  post->addWidget(range_max, 1);
  post->addSpacing(12);
  post->addWidget(new QLabel(ResultsPanel::tr("Deformation x"), parent));
  post->addWidget(deform);
  return post;
}

/// History of one element or node in the plot panel (the fringe's field).
QHBoxLayout* history_row(QWidget* parent, QComboBox*& kind, QSpinBox*& id, QPushButton*& plot) {
  auto* hist = new QHBoxLayout();
  kind = new QComboBox(parent);
  kind->setObjectName("historyKind");
  kind->addItems({ResultsPanel::tr("Element"), ResultsPanel::tr("Node")});
  id = new QSpinBox(parent);
  id->setObjectName("historyId");
  id->setRange(0, 0);
  plot = new QPushButton(ResultsPanel::tr("Plot history of fringe"), parent);
  plot->setObjectName("historyPlot");
  hist->addWidget(new QLabel(ResultsPanel::tr("History:"), parent));
  hist->addWidget(kind);
  hist->addWidget(id);
  hist->addWidget(plot);
  hist->addStretch(1);
  return hist;
}

} // namespace

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("resultsPanel");
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(0, 0, 0, 0);

  auto* bar = new QHBoxLayout();
  play_ = new QToolButton(this);
  play_->setObjectName("playButton");
  play_->setText(tr("Play"));
  play_->setCheckable(true);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("timeSlider");
  slider_->setRange(0, 0);
  slider_->setMinimumWidth(160);
  time_label_ = new QLabel(tr("t = -"), this);
  time_label_->setObjectName("timeLabel");
  time_label_->setMinimumWidth(110);
  fringe_ = new QComboBox(this);
  fringe_->setObjectName("fringeCombo");
  fringe_->setMinimumContentsLength(14);
  view_kind_ = new QComboBox(this);
  view_kind_->setObjectName("viewCombo");
  view_kind_->addItems({tr("Iso"), tr("Front"), tr("Back"), tr("Section")});
  gelatin_ = new QCheckBox(tr("Gelatin (vf 0.5)"), this);
  gelatin_->setObjectName("showGelatin");
  gelatin_->setChecked(true);
  eroded_ = new QCheckBox(tr("Hide eroded"), this);
  eroded_->setObjectName("hideEroded");
  eroded_->setChecked(true);
  bar->addWidget(play_);
  bar->addWidget(slider_, 1);
  bar->addWidget(time_label_);
  top->addLayout(bar);
  auto* opts = new QHBoxLayout();
  opts->addWidget(new QLabel(tr("Fringe:"), this));
  opts->addWidget(fringe_, 1);
  opts->addWidget(view_kind_);
  opts->addWidget(gelatin_);
  opts->addWidget(eroded_);
  top->addLayout(opts);

  top->addLayout(post_row(this, range_auto_, range_min_, range_max_, deform_));
  top->addLayout(history_row(this, history_kind_, history_id_, history_plot_));
  top->addLayout(probe_row());

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->setObjectName("viewSplitter");
  view_ = new RenderView(split);
  compare_view_ = new RenderView(split);
  compare_view_->setObjectName("compareView");
  compare_view_->hide();
  split->addWidget(view_);
  split->addWidget(compare_view_);
  top->addWidget(split, 1);

  timer_ = new QTimer(this);
  timer_->setObjectName("playTimer");
  timer_->setInterval(150);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (slider_->value() >= slider_->maximum()) {
      play_->setChecked(false);
      return;
    }
    slider_->setValue(slider_->value() + 1);
  });
  connect(play_, &QToolButton::toggled, this, [this](bool on) {
    if (on && slider_->value() >= slider_->maximum()) slider_->setValue(0);
    on ? timer_->start() : timer_->stop();
    play_->setText(on ? tr("Stop") : tr("Play"));
  });
  connect(slider_, &QSlider::valueChanged, this, [this] { show_current(); });
  connect(fringe_, &QComboBox::currentIndexChanged, this, [this] { show_current(); });
  connect(view_kind_, &QComboBox::currentIndexChanged, this, [this] { show_current(); });
  connect(gelatin_, &QCheckBox::toggled, this, [this] { show_current(); });
  connect(eroded_, &QCheckBox::toggled, this, [this] { show_current(); });
  connect(range_auto_, &QCheckBox::toggled, this, [this](bool on) { on_range_auto(on); });
  for (auto* b : {range_min_, range_max_, deform_})
    connect(b, &QDoubleSpinBox::valueChanged, this, [this] {
      // min >= max draws the automatic range; the boxes say so in red.
      const bool bad = range_min_->value() >= range_max_->value();
      for (auto* r : {range_min_, range_max_}) {
        r->setStyleSheet(bad ? "color: #b00020;" : "");
        r->setToolTip(bad ? tr("min must be below max: the automatic range is drawn") : "");
      }
      show_current();
    });
  connect(history_kind_, &QComboBox::currentIndexChanged, this, [this] { update_history_limit(); });
  connect(history_plot_, &QPushButton::clicked, this, [this] { plot_history(); });
  connect_probes();
}

void ResultsPanel::on_range_auto(bool automatic) {
  range_min_->setEnabled(!automatic);
  range_max_->setEnabled(!automatic);
  if (!automatic) {
    // Start from the range drawn now, so unticking changes nothing until a number is edited.
    if (const auto r = view_->colour_range()) {
      const QSignalBlocker a(range_min_), b(range_max_);
      range_min_->setValue(r->first);
      range_max_->setValue(r->second);
    }
  }
  show_current();
}

void ResultsPanel::update_history_limit() {
  int count = 0;
  if (const auto f = reference_frame(); f && f->shell)
    count = static_cast<int>(history_kind_->currentIndex() == 0 ? f->shell->quads.size()
                                                                : f->shell->x.size());
  history_id_->setRange(0, std::max(0, count - 1));
  history_plot_->setEnabled(count > 0);
}

void ResultsPanel::set_history_target(si::io::Entity entity, int id) {
  history_kind_->setCurrentIndex(entity == si::io::Entity::element ? 0 : 1);
  history_id_->setValue(id);
}

bool ResultsPanel::plot_history() {
  const auto o = scene_options();
  const auto entity =
      history_kind_->currentIndex() == 0 ? si::io::Entity::element : si::io::Entity::node;
  if (o.field.empty()) {
    emit history_failed(tr("choose a fringe field to plot its history"));
    return false;
  }
  try {
    // A lazy set: the history over the files, reading only the shell files (softimpact history).
    std::vector<std::shared_ptr<const si::Frame>> held;
    std::vector<const si::Frame*> frames;
    if (!frames_.lazy())
      for (std::size_t i = 0; i < frames_.size(); ++i)
        frames.push_back(held.emplace_back(frames_.at(i)).get());
    const auto h =
        frames_.lazy()
            ? si::io::field_history(*frames_.reader(), entity, history_id_->value(), o.field,
                                    o.component)
            : si::io::field_history(frames, entity, history_id_->value(), o.field, o.component);
    if (h.time_s.empty()) {
      emit history_failed(tr("no frame with a shell to take a history from"));
      return false;
    }
    emit history_ready(h);
    return true;
  } catch (const std::exception& e) {
    emit history_failed(QString::fromStdString(e.what()));
    return false;
  }
}

void ResultsPanel::clear() {
  play_->setChecked(false);
  frames_ = {};
  compare_frames_ = {};
  compare_view_->hide();
  const QSignalBlocker b(slider_);
  slider_->setRange(0, 0);
  view_->set_frame(nullptr, scene_options());
  time_label_->setText(tr("t = -"));
}

void ResultsPanel::add_frame(std::shared_ptr<const si::Frame> frame) {
  const bool follow = frames_.empty() || slider_->value() == slider_->maximum();
  frames_.push_back(std::move(frame));
  if (frames_.size() == 1) refresh_fringes();
  const QSignalBlocker b(slider_);
  slider_->setRange(0, frame_count() - 1);
  if (follow) slider_->setValue(slider_->maximum());
  // Render once the queued frames are in: a solver faster than the renderer must not make the
  // event loop fall behind (Cancel would wait behind a queue of renders).
  if (!render_pending_) {
    render_pending_ = true;
    QTimer::singleShot(0, this, [this] { flush(); });
  }
}

void ResultsPanel::flush() {
  if (!render_pending_) return;
  render_pending_ = false;
  show_current();
}

void ResultsPanel::set_frames(si::io::FrameSet frames, const QString& title) {
  clear();
  title_ = title;
  frames_ = std::move(frames);
  {
    // The slider first: a lazy set takes its fringe names from the frame shown, the last.
    const QSignalBlocker b(slider_);
    slider_->setRange(0, std::max(0, frame_count() - 1));
    slider_->setValue(slider_->maximum());
  }
  refresh_fringes();
  show_current();
}

void ResultsPanel::set_compare_frames(si::io::FrameSet frames, const QString& title) {
  compare_frames_ = std::move(frames);
  compare_title_ = title;
  compare_view_->setVisible(!compare_frames_.empty());
  show_current();
}

void ResultsPanel::refresh_fringes() {
  const QString keep = fringe_->currentText();
  const QSignalBlocker b(fringe_);
  fringe_->clear();
  fringes_.clear();
  if (const auto f = reference_frame()) fringes_ = fringes_of(*f);
  fringes_.insert(fringes_.begin(), Fringe{tr("Plain surface"), "", -1});
  for (const auto& f : fringes_) fringe_->addItem(f.label);
  const int i = fringe_->findText(keep);
  fringe_->setCurrentIndex(i >= 0 ? i : (fringes_.size() > 1 ? 1 : 0));
  update_history_limit();
  refresh_line_fields();
}

bool ResultsPanel::select_fringe(const std::string& field, int component) {
  for (std::size_t i = 0; i < fringes_.size(); ++i)
    if (fringes_[i].field == field && fringes_[i].component == component) {
      fringe_->setCurrentIndex(static_cast<int>(i));
      return true;
    }
  return false;
}

int ResultsPanel::current_index() const {
  return frames_.empty() ? -1 : slider_->value();
}

void ResultsPanel::set_current_index(int index) {
  slider_->setValue(index);
}

void ResultsPanel::set_current_time(double time_s) {
  if (frames_.empty()) return;
  set_current_index(static_cast<int>(frames_.nearest(time_s)));
}

double ResultsPanel::current_time() const {
  const int i = current_index();
  return i >= 0 ? frames_.time(static_cast<std::size_t>(i)) : 0.0;
}

si::render::SceneOptions ResultsPanel::scene_options() const {
  si::render::SceneOptions o;
  const int i = fringe_->currentIndex();
  if (i >= 0 && i < static_cast<int>(fringes_.size())) {
    o.field = fringes_[static_cast<std::size_t>(i)].field;
    o.component = fringes_[static_cast<std::size_t>(i)].component;
  }
  o.view = static_cast<si::render::View>(view_kind_->currentIndex());
  o.show_gelatin = gelatin_->isChecked();
  o.hide_eroded = eroded_->isChecked();
  if (!range_auto_->isChecked() && range_min_->value() < range_max_->value())
    o.range = std::make_pair(range_min_->value(), range_max_->value());
  o.deform_scale = deform_->value();
  if (clip_on_->isChecked()) {
    si::render::ClipPlane c;
    const int axis = clip_axis_->currentIndex();
    c.origin[static_cast<std::size_t>(axis)] = clip_pos_->value() * 1e-3;
    c.normal = {0, 0, 0};
    c.normal[static_cast<std::size_t>(axis)] = clip_flip_->isChecked() ? -1.0 : 1.0;
    o.clip = c;
  }
  o.probe_line = line_;
  return o;
}

void ResultsPanel::show_current() {
  render_pending_ = false;
  const int i = current_index();
  if (i < 0) return;
  std::shared_ptr<const si::Frame> f;
  try {
    f = frames_.at(static_cast<std::size_t>(i));
  } catch (const std::exception& e) {
    emit frame_failed(QString::fromStdString(e.what())); // a damaged frame file: the log says
    return;
  }
  auto opt = scene_options();
  const QString t = QString("t = %1 ms").arg(f->time * 1e3, 0, 'f', 3);
  time_label_->setText(t);
  opt.title = (title_.isEmpty() ? QString() : title_ + "  ").toStdString() + t.toStdString();
  if (opt.deform_scale != 1.0)
    opt.title += QString("  deformation x %1").arg(opt.deform_scale).toStdString();
  view_->set_frame(f, opt);
  if (!compare_frames_.empty()) {
    // The second run at the nearest output time.
    const auto g = compare_frames_.at(compare_frames_.nearest(f->time));
    opt.title = (compare_title_ + "  ").toStdString() +
                QString("t = %1 ms").arg(g->time * 1e3, 0, 'f', 3).toStdString();
    compare_view_->set_frame(g, opt);
  }
  emit time_changed(f->time);
}

std::shared_ptr<const si::Frame> ResultsPanel::reference_frame(bool grid) const {
  if (frames_.empty()) return nullptr;
  if (frames_.lazy()) {
    const int i = current_index();
    return frames_.at(i >= 0 && i < frame_count() ? static_cast<std::size_t>(i)
                                                  : frames_.size() - 1);
  }
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (const auto f = frames_.at(i); f && (grid ? f->grid.has_value() : f->shell.has_value()))
      return f;
  return nullptr;
}

} // namespace si::studio
