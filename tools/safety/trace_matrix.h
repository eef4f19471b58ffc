#pragma once
// The matrix a reviewer opens (build/safety/traceability.md): per hazard its risk before
// and after, its controls, the tests that verify them and their result in this run; then
// the controls, the requirements, the use errors and the tests, each with its verdict.
#include <string>

#include "tools/safety/problem.h"
#include "tools/safety/safety_records.h"
#include "tools/safety/trace_check.h"

namespace exo::safety {

struct MatrixContext {
    std::string run_started;  // the ctest run's start, from LastTest.log
    std::string revision;     // the commit checked, when known
};

std::string traceabilityMarkdown(const SafetyFile& file, const Trace& trace,
                                 const Problems& problems, const MatrixContext& context);

}  // namespace exo::safety
