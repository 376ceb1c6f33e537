// gtest main with a QApplication: the GUI tests need one for widgets, timers and queued signals.
// Test discovery at build time (--gtest_list_tests) runs without a display, hence no QApplication.
#include <QApplication>
#include <cstring>
#include <gtest/gtest.h>
#include <memory>

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing |= std::strcmp(argv[i], "--gtest_list_tests") == 0;
  std::unique_ptr<QApplication> app;
  if (!listing) {
    app = std::make_unique<QApplication>(argc, argv);
    QApplication::setOrganizationName("SoftImpactTests"); // the tests' QSettings, not the user's
    QApplication::setApplicationName("studio-tests");
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
