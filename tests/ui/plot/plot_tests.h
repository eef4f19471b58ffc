#pragma once
// The test classes of exorehab_ui_plot_tests, one per file; main() runs them all.

namespace exo::ui::test {

int runRingTests(int argc, char** argv);
int runReductionTests(int argc, char** argv);
int runAxisTests(int argc, char** argv);
int runCanvasTests(int argc, char** argv);
int runPdfTests(int argc, char** argv);
int runWidgetTests(int argc, char** argv);
int runLayerCacheTests(int argc, char** argv);

}  // namespace exo::ui::test
