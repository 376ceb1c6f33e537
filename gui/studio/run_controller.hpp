#pragma once
// Runs a case in a worker thread. The solver thread talks to the GUI only through queued signals
// carrying immutable snapshots, so the event loop never waits on the solver. Pause blocks the
// solver inside on_progress (condition variable); Cancel is polled by the solver every cycle and
// also releases a paused run.
#include "core/case.hpp"
#include "core/run.hpp"

#include <QObject>
#include <QString>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>

class QThread;

namespace si::studio {

using RunFunction =
    std::function<void(const si::Case&, const std::filesystem::path&, si::RunObserver&)>;

/// si::driver::run_case when the driver has landed, otherwise the synthetic run.
RunFunction default_run_function();

class RunController : public QObject {
  Q_OBJECT
public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override; ///< cancels and joins a running worker

  void set_run_function(RunFunction f) { run_ = std::move(f); }
  /// Starts the run; false (and nothing started) when a run is already going.
  bool start(const si::Case& c, const std::filesystem::path& out_dir);
  void pause();
  void resume();
  void cancel();
  bool running() const { return thread_ != nullptr; }
  bool paused() const;
  const std::filesystem::path& out_dir() const { return out_dir_; }

signals:
  void started();
  void progress(si::Progress p);
  void frame(std::shared_ptr<const si::Frame> f);
  void log(int level, QString message); ///< level: si::LogLevel
  void paused_changed(bool paused);
  /// ok: no exception; cancelled: stopped by cancel(); error: the exception text.
  void finished(bool ok, bool cancelled, QString error);

private:
  struct Shared; // state shared with the solver thread (outlives the controller if needed)
  class Bridge;
  RunFunction run_;
  std::shared_ptr<Shared> shared_;
  QThread* thread_ = nullptr;
  std::filesystem::path out_dir_;
};

} // namespace si::studio

Q_DECLARE_METATYPE(si::Progress)
Q_DECLARE_METATYPE(std::shared_ptr<const si::Frame>)
