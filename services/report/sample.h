#pragma once
// One plotted sample: the time in seconds (since the session started) and its value.

namespace exo::report {

struct Sample {
    double t = 0.0;
    double value = 0.0;
};

}  // namespace exo::report
