#pragma once
// Colours and sizes of the plots. The series colours are the Okabe-Ito palette, told apart
// with the common colour-vision deficiencies (its yellow is left out: unreadable on white).
// Sizes are in units of 1/96 inch: one pixel on a normal screen, scaled on a PDF page.
#include <QColor>

namespace exo::ui::plot_style {

constexpr int kSeriesColorCount = 7;

inline QColor seriesColor(int index) {
    static const QColor kColors[] = {
        QColor(0x00, 0x72, 0xB2),  // blue
        QColor(0xD5, 0x5E, 0x00),  // vermillion
        QColor(0x00, 0x9E, 0x73),  // bluish green
        QColor(0xCC, 0x79, 0xA7),  // reddish purple
        QColor(0xE6, 0x9F, 0x00),  // orange
        QColor(0x56, 0xB4, 0xE9),  // sky blue
        QColor(0x00, 0x00, 0x00),  // black
    };
    static_assert(sizeof(kColors) / sizeof(kColors[0]) == kSeriesColorCount);
    return kColors[((index % kSeriesColorCount) + kSeriesColorCount) % kSeriesColorCount];
}

inline QColor background() { return QColor(0xFF, 0xFF, 0xFF); }
inline QColor text() { return QColor(0x20, 0x20, 0x20); }
inline QColor mutedText() { return QColor(0x70, 0x70, 0x70); }
inline QColor frame() { return QColor(0x60, 0x60, 0x60); }
inline QColor grid() { return QColor(0xE2, 0xE2, 0xE2); }
inline QColor marker() { return QColor(0x33, 0x33, 0x33); }

constexpr int kTitlePixels = 14;
constexpr int kLabelPixels = 12;
constexpr double kSeriesWidth = 1.0;  // wider lines cost the stroker on every frame
constexpr double kPadding = 6.0;
constexpr double kTickLength = 4.0;
constexpr double kLegendSwatch = 18.0;
constexpr int kMaxColumns = 4096;  // the reduction's resolution limit (PDF pages)

}  // namespace exo::ui::plot_style
