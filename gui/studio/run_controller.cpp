#include "studio/run_controller.hpp"

#include <QThread>
#include <atomic>
#include <chrono>

namespace si::studio {

struct RunController::Shared {
  std::mutex mutex;
  std::condition_variable wake;
  bool paused = false;
  std::atomic<bool> cancel{false};
  // Written by the worker before it ends, read by the GUI thread after QThread::finished.
  bool ok = false;
  QString error;
};

// The observer the solver sees. It runs on the solver thread: it only emits signals (queued to
// the GUI thread because the controller lives there) and waits while paused.
class RunController::Bridge : public si::RunObserver {
public:
  Bridge(RunController* owner, std::shared_ptr<Shared> shared)
      : owner_(owner), shared_(std::move(shared)) {}

  void on_progress(const si::Progress& p) override {
    // Throttled: the solver may report every cycle; the GUI needs ~20 updates per second.
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ >= std::chrono::milliseconds(50) || p.time_s >= p.end_time_s) {
      last_ = now;
      emit owner_->progress(p);
    }
    std::unique_lock lock(shared_->mutex);
    if (shared_->paused) {
      emit owner_->paused_changed(true);
      shared_->wake.wait(lock, [&] { return !shared_->paused || shared_->cancel.load(); });
      emit owner_->paused_changed(false);
    }
  }
  void on_frame(std::shared_ptr<const si::Frame> f) override { emit owner_->frame(std::move(f)); }
  void on_log(si::LogLevel level, const std::string& message) override {
    emit owner_->log(static_cast<int>(level), QString::fromStdString(message));
  }
  bool cancel_requested() override { return shared_->cancel.load(); }
  /// Cancel keeps a checkpoint (`softimpact run --restart DIR` goes on from it).
  bool checkpoint_requested() override { return shared_->cancel.load(); }

private:
  RunController* owner_;
  std::shared_ptr<Shared> shared_;
  std::chrono::steady_clock::time_point last_{};
};

RunController::RunController(QObject* parent) : QObject(parent), run_(default_run_function()) {
  setObjectName("runController");
  qRegisterMetaType<si::Progress>();
  qRegisterMetaType<std::shared_ptr<const si::Frame>>();
}

RunController::~RunController() {
  if (thread_) {
    cancel();
    thread_->wait();
    delete thread_;
  }
}

bool RunController::start(const si::Case& c, const std::filesystem::path& out_dir) {
  if (thread_ || !run_) return false;
  shared_ = std::make_shared<Shared>();
  out_dir_ = out_dir;
  auto shared = shared_;
  auto run = run_;
  thread_ = QThread::create([this, shared, run, c, out_dir] {
    Bridge bridge(this, shared);
    try {
      run(c, out_dir, bridge);
      shared->ok = true;
    } catch (const std::exception& e) {
      shared->error = QString::fromStdString(e.what());
      emit log(static_cast<int>(si::LogLevel::error), shared->error);
    }
  });
  thread_->setObjectName("solverThread");
  connect(thread_, &QThread::finished, this, [this] {
    const bool ok = shared_->ok, cancelled = shared_->cancel.load();
    const QString error = shared_->error;
    thread_->deleteLater();
    thread_ = nullptr;
    emit finished(ok, cancelled, error);
  });
  thread_->start();
  emit started();
  return true;
}

void RunController::pause() {
  if (!shared_) return;
  std::lock_guard lock(shared_->mutex);
  shared_->paused = true;
}

void RunController::resume() {
  if (!shared_) return;
  {
    std::lock_guard lock(shared_->mutex);
    shared_->paused = false;
  }
  shared_->wake.notify_all();
}

void RunController::cancel() {
  if (!shared_) return;
  {
    std::lock_guard lock(shared_->mutex);
    shared_->cancel = true;
  }
  shared_->wake.notify_all();
}

bool RunController::paused() const {
  if (!shared_) return false;
  std::lock_guard lock(shared_->mutex);
  return shared_->paused;
}

} // namespace si::studio
