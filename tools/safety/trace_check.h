#pragma once
// The traceability check: each tag resolved to the CTest tests that ran it and its result
// in this run, then each risk control and safety requirement judged by its tests.
//
// It fails (a problem) when: a tag names an id that is no risk control or requirement; no
// CTest test runs a tagged test, or this run lacks it; a tagged test failed; an implemented
// risk control or safety requirement has no tagged test, or none that passed here. A test
// skipped for a reason of the machine (no QEMU, no PostgreSQL) is "not run here": that
// fails only when it leaves a control or requirement without a test that passed. Planned
// entries (an open issue implements them) need no test yet.
#include <map>
#include <string>
#include <vector>

#include "tools/safety/ctest_inventory.h"
#include "tools/safety/ctest_results.h"
#include "tools/safety/problem.h"
#include "tools/safety/safety_records.h"
#include "tools/safety/test_tags.h"

namespace exo::safety {

struct TestVerdict {
    TaggedTest test;
    std::vector<std::string> ctest_names;  // the CTest tests that run it
    Result result;
};

// What an id's tests gave in this run.
struct Coverage {
    std::vector<std::size_t> tests;  // indices into Trace::verdicts
    int passed = 0;
    int failed = 0;
    int skipped = 0;
    int missing = 0;
    std::string verdict;  // "verified", "FAILED", "not verified here", "no test", "planned"
};

struct Trace {
    std::vector<TestVerdict> verdicts;
    std::map<std::string, Coverage> coverage;  // RC-n and REQ-n
    std::vector<std::string> notes;            // worth saying, not failures
};

Trace traceTests(const SafetyFile& file, const std::vector<TaggedTest>& tests,
                 const Inventory& inventory, const CtestRun& run, Problems& problems);

}  // namespace exo::safety
