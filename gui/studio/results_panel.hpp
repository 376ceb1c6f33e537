#pragma once
// Results of one run (and optionally a second one to compare): time slider and play, fringe
// choice, gelatin / eroded / view options, and one or two RenderViews side by side.
#include "core/frame.hpp"
#include "io/results/field_history.hpp"
#include "io/results/field_line.hpp"
#include "io/results/frame_set.hpp"
#include "render/renderer.hpp"

#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <vector>

class QSlider;
class QLabel;
class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;
class QHBoxLayout;
class QPushButton;
class QToolButton;
class QTimer;
class QLineEdit;

namespace si::studio {

class RenderView;

/// One entry of the fringe menu: a field and a component (-1 = scalar or magnitude).
struct Fringe {
  QString label;
  std::string field;
  int component = -1;
};
/// The fringes a frame offers: damage per direction and mean, failed layers, out-of-plane (z)
/// displacement and its magnitude, stresses; then any other shell field.
std::vector<Fringe> fringes_of(const si::Frame& frame);

class ResultsPanel : public QWidget {
  Q_OBJECT
public:
  explicit ResultsPanel(QWidget* parent = nullptr);

  void clear();
  /// Live runs: appends a frame; the view follows when the slider was at the last frame.
  void add_frame(std::shared_ptr<const si::Frame> frame);
  /// Draws a frame added by add_frame now rather than when the event loop is idle.
  void flush();
  /// Shows a run's frames: held in memory, or a lazy set read as they are shown.
  void set_frames(si::io::FrameSet frames, const QString& title);
  void set_frames(std::vector<std::shared_ptr<const si::Frame>> frames, const QString& title) {
    set_frames(si::io::FrameSet(std::move(frames)), title);
  }
  /// Second run shown beside the first at the nearest time; empty turns compare mode off.
  void set_compare_frames(si::io::FrameSet frames, const QString& title);
  void set_title(const QString& title) { title_ = title; }

  int frame_count() const { return static_cast<int>(frames_.size()); }
  const si::io::FrameSet& frames() const { return frames_; }
  int current_index() const;
  void set_current_index(int index);
  void set_current_time(double time_s); ///< the frame nearest `time_s`
  double current_time() const;
  si::render::SceneOptions scene_options() const;
  bool select_fringe(const std::string& field, int component = -1);
  RenderView* view() const { return view_; }
  RenderView* compare_view() const { return compare_view_; }
  bool comparing() const { return !compare_frames_.empty(); }

  /// Time history of the current fringe at the element (cell field) or node (point field) chosen
  /// in the history row, over the frames shown; emits history_ready, or history_failed with the
  /// reason (unknown field for that kind, id out of range) and returns false.
  bool plot_history();
  /// The history row's id (the view's element pick sets it).
  void set_history_target(si::io::Entity entity, int id);
  /// A click on the view: the history of the current fringe at the picked element (cell field)
  /// or its nearest node (point field), plotted at once.
  void on_pick(const si::render::PickResult& r);

  using Line = std::array<std::array<double, 3>, 2>;
  /// The probe line (m): drawn in the view, its end points in the line boxes (mm).
  void set_line(const Line& line);
  std::optional<Line> line() const { return line_; }
  /// The line field (a grid cell or node field) along the probe line at the frame shown,
  /// through si::io::sample_line (the CLI's `softimpact line`); emits line_ready or line_failed.
  bool plot_line(int samples = 200);

signals:
  void time_changed(double time_s);
  void history_ready(const si::io::FieldHistory& history);
  void history_failed(const QString& reason);
  void line_ready(const si::io::LineProfile& profile, double time_s);
  void line_failed(const QString& reason);
  void frame_failed(const QString& reason); ///< a lazy frame's file could not be read

private:
  void show_current();
  void refresh_fringes();
  void on_range_auto(bool automatic);
  void update_history_limit();
  QHBoxLayout* probe_row();
  void connect_probes();
  void refresh_line_fields();
  bool point_field(const std::string& name) const;
  /// A frame to take field names from: the first with a shell (or grid) when held in memory;
  /// for a lazy set the one shown (or the last), so nothing else is read.
  std::shared_ptr<const si::Frame> reference_frame(bool grid = false) const;

  si::io::FrameSet frames_, compare_frames_;
  QString title_, compare_title_;
  QSlider* slider_;
  QLabel* time_label_;
  QToolButton* play_;
  QTimer* timer_;
  QComboBox* fringe_;
  QComboBox* view_kind_;
  QCheckBox* gelatin_;
  QCheckBox* eroded_;
  QCheckBox* range_auto_;
  QDoubleSpinBox* range_min_;
  QDoubleSpinBox* range_max_;
  QDoubleSpinBox* deform_;
  QComboBox* history_kind_;
  QSpinBox* history_id_;
  QPushButton* history_plot_;
  QCheckBox* clip_on_;
  QComboBox* clip_axis_;
  QDoubleSpinBox* clip_pos_;
  QCheckBox* clip_flip_;
  QLineEdit *line_from_, *line_to_;
  QComboBox* line_field_;
  QToolButton* line_draw_;
  QPushButton* line_plot_;
  std::optional<Line> line_;
  RenderView* view_;
  RenderView* compare_view_;
  std::vector<Fringe> fringes_;
  bool render_pending_ = false;
};

} // namespace si::studio
