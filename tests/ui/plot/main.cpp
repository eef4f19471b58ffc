// Runs every test class of the plot component in one QApplication (offscreen by default).
#include <QApplication>

#include "tests/ui/plot/plot_tests.h"

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    using namespace exo::ui::test;
    int failed = 0;
    for (auto run : {runRingTests, runReductionTests, runAxisTests, runCanvasTests, runPdfTests,
                     runWidgetTests, runLayerCacheTests}) {
        failed += run(argc, argv) != 0 ? 1 : 0;
    }
    return failed == 0 ? 0 : 1;
}
