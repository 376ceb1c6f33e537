// softimpact-studio: the desktop app. Options make it scriptable (screenshots, demos):
//   softimpact-studio [--case FILE] [--open RUN_DIR] [--run] [--screenshot PNG] [--synthetic]
#include "studio/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SoftImpact");
  QApplication::setApplicationName("softimpact-studio");
  QCommandLineParser cli;
  cli.setApplicationDescription("SoftImpact Studio: set up, run, watch and compare impact cases");
  cli.addHelpOption();
  const QCommandLineOption case_opt("case", "Case file to load.", "file");
  const QCommandLineOption open_opt("open", "Result folder to open.", "dir");
  const QCommandLineOption run_opt("run", "Start the run at once.");
  const QCommandLineOption shot_opt("screenshot",
                                    "After the run (or opening), save a picture "
                                    "of the window and quit.",
                                    "png");
  const QCommandLineOption synth_opt("synthetic", "Use the synthetic run instead of the solver.");
  cli.addOptions({case_opt, open_opt, run_opt, shot_opt, synth_opt});
  cli.process(app);

  si::studio::MainWindow w;
  if (cli.isSet(synth_opt)) w.findChild<QAction*>("actionSyntheticRun")->trigger();
  w.show();
  if (cli.isSet(case_opt) && !w.load_case(cli.value(case_opt))) return 2;
  if (cli.isSet(open_opt) && !w.open_result(cli.value(open_opt))) return 2;
  const QString shot = cli.value(shot_opt);
  auto save_and_quit = [&w, shot] {
    QApplication::processEvents();
    const bool ok = w.grab().save(shot);
    std::fprintf(stderr, "%s %s\n", ok ? "wrote" : "could not write", qPrintable(shot));
    QApplication::exit(ok ? 0 : 1);
  };
  if (cli.isSet(run_opt)) {
    if (!shot.isEmpty())
      QObject::connect(&w, &si::studio::MainWindow::run_done, &w,
                       [&](bool ok, bool) { ok ? save_and_quit() : QApplication::exit(1); });
    QTimer::singleShot(0, &w, [&w] {
      if (!w.start_run()) QApplication::exit(2);
    });
  } else if (!shot.isEmpty()) {
    QTimer::singleShot(200, &w, save_and_quit);
  }
  return QApplication::exec();
}
