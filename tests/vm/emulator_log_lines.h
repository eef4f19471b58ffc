#pragma once
// The drive emulator's bench log (hal/epos2/emulator_log.h) as the guest test reads it.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "guest_processes.h"

namespace exo::hal::test {

struct LogLine {
    double t = 0.0;
    int node = 0;  // 0: a torque line
    std::string state;
    bool heartbeat = false;
    double torque[2] = {0.0, 0.0};
};

inline std::vector<LogLine> parseLog(const std::string& text) {
    std::vector<LogLine> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        LogLine l;
        char state[64] = {};
        if (std::sscanf(line.c_str(), "t=%lf torque shoulder=%lf elbow=%lf", &l.t, &l.torque[0],
                        &l.torque[1]) == 3) {
            lines.push_back(l);
        } else if (std::sscanf(line.c_str(), "t=%lf node=%d state=\"%63[^\"]\"", &l.t, &l.node,
                               state) == 3) {
            l.state = state;
            lines.push_back(l);
        } else if (std::sscanf(line.c_str(), "t=%lf node=%d master-heartbeat", &l.t, &l.node) ==
                   2) {
            l.heartbeat = true;
            lines.push_back(l);
        }
    }
    return lines;
}

// Polls the emulator's log until `done` says yes, or `timeout` s.
template <class Done>
inline bool waitForLog(const std::string& path, double timeout, Done done) {
    const double end = monotonicNow() + timeout;
    while (monotonicNow() < end) {
        if (done(readFile(path))) return true;
        sleepFor(0.02);
    }
    return false;
}

// The log without the heartbeat and torque lines.
inline std::string stateLines(const std::string& log) {
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        if (line.find("state=") != std::string::npos || line[0] == '#') out += line + "\n";
    }
    return out;
}

// The gaps between the master's heartbeats at a node that are over 20 ms.
inline std::string heartbeatGaps(const std::vector<LogLine>& lines, int node) {
    std::string out;
    double last = -1.0;
    for (const LogLine& l : lines) {
        if (l.node != node || !l.heartbeat) continue;
        if (last > 0.0 && l.t - last > 0.020) {
            out += "  t=" + std::to_string(l.t) + " gap " + std::to_string((l.t - last) * 1e3) +
                   " ms\n";
        }
        last = l.t;
    }
    return out;
}

inline bool bothEnabled(const std::string& log) {
    int enabled = 0;
    for (const LogLine& l : parseLog(log)) {
        if (l.node != 0 && l.state == "Operation enabled") ++enabled;
    }
    return enabled >= 2;
}

// What one try of a case saw.

}  // namespace exo::hal::test
