#include "tools/safety/trace_check.h"

#include <algorithm>
#include <set>

namespace exo::safety {
namespace {

// The result of several runs of one test (instances, CTest tests): any failure fails it.
void combine(Result& into, const Result& r) {
    if (r.outcome == Outcome::Failed || into.outcome == Outcome::Failed) {
        into.outcome = Outcome::Failed;
    } else if (r.outcome == Outcome::Passed || into.outcome == Outcome::Passed) {
        into.outcome = Outcome::Passed;
    } else if (r.outcome == Outcome::Skipped || into.outcome == Outcome::Skipped) {
        into.outcome = Outcome::Skipped;
        if (into.reason.empty()) into.reason = r.reason;
    }
}

Result ctestResult(const CtestRun& run, const std::string& name) {
    const auto found = run.results.find(name);
    return found == run.results.end() ? Result{} : found->second;
}

// A test reported inside the output of the CTest test that runs its executable.
Result reportedIn(const CtestRun& run, const CtestTest& container, const TaggedTest& test,
                  const std::string& where, Problems& problems) {
    const Result whole = ctestResult(run, container.name);
    if (whole.outcome == Outcome::Skipped || whole.outcome == Outcome::NotRun) return whole;
    const auto output = run.outputs.find(container.name);
    const std::string text = output == run.outputs.end() ? std::string() : output->second;
    Result r = test.kind == TestKind::QtTest ? qtResultIn(text, test.name)
                                             : gtestResultIn(text, test.name);
    if (r.outcome != Outcome::NotRun) return r;
    if (whole.outcome == Outcome::Failed) {
        return {Outcome::Failed, container.name + " failed before reporting it"};
    }
    problems.push_back({where, container.name + " ran but reported no result for " + test.label() +
                                   " (a helper tagged instead of a test?)"});
    return {Outcome::Failed, "no result reported"};
}

Result resultOf(const TaggedTest& test, const std::vector<const CtestTest*>& runners,
                const CtestRun& run, const std::string& where, std::vector<std::string>& names,
                Problems& problems) {
    Result result;
    std::vector<const CtestTest*> direct;
    for (const auto* t : runners) {
        if (test.kind == TestKind::ShellCase ||
            (test.kind == TestKind::GTest && isGTestInstance(t->name, test.name))) {
            direct.push_back(t);
        }
    }
    if (!direct.empty()) {
        for (const auto* t : direct) {
            names.push_back(t->name);
            combine(result, ctestResult(run, t->name));
        }
        return result;
    }
    // Otherwise the CTest tests that run the whole executable (the Qt tests, the VM's
    // script), not those that pick one GoogleTest test each with --gtest_filter.
    for (const auto* t : runners) {
        const bool picks_one = std::any_of(t->command.begin(), t->command.end(), [](const auto& a) {
            return a.rfind("--gtest_filter=", 0) == 0;
        });
        if (picks_one) continue;
        names.push_back(t->name);
        combine(result, reportedIn(run, *t, test, where, problems));
    }
    if (names.empty()) {
        problems.push_back({where,
                            "its executable's CTest tests do not include it (renamed, "
                            "disabled, or not rediscovered?)"});
        return {Outcome::Failed, "not registered"};
    }
    return result;
}

}  // namespace

Trace traceTests(const SafetyFile& file, const std::vector<TaggedTest>& tests,
                 const Inventory& inventory, const CtestRun& run, Problems& problems) {
    Trace trace;
    std::set<std::string> verifiable, other;
    for (const auto& c : file.controls) verifiable.insert(c.id);
    for (const auto& r : file.requirements) verifiable.insert(r.id);
    for (const auto& h : file.hazards) other.insert(h.id);
    for (const auto& x : file.external) other.insert(x.id);
    for (const auto& u : file.use_errors) other.insert(u.id);

    for (const auto& test : tests) {
        const std::string where =
            test.file + ":" + std::to_string(test.line) + " (" + test.label() + ")";
        TestVerdict v;
        v.test = test;
        for (const auto& id : test.ids) {
            if (other.count(id) != 0) {
                problems.push_back({where, id + " is no risk control or requirement: a test "
                                                "verifies RC-n or REQ-n"});
            } else if (verifiable.count(id) == 0) {
                problems.push_back({where, "names " + id + ", an unknown id"});
            }
        }
        const auto runners = runnersOf(inventory, test);
        if (runners.empty()) {
            problems.push_back({where,
                                "no CTest test runs it (is it registered, and is the "
                                "build's compile_commands.json current?)"});
        } else {
            v.result = resultOf(test, runners, run, where, v.ctest_names, problems);
            if (v.result.outcome == Outcome::Failed) {
                problems.push_back({where, "failed in this run"});
            } else if (v.result.outcome == Outcome::NotRun) {
                problems.push_back({where,
                                    "not in this run's results: run the whole suite "
                                    "(the README's test command) before the check"});
            }
        }
        const std::size_t index = trace.verdicts.size();
        trace.verdicts.push_back(std::move(v));
        for (const auto& id : test.ids) trace.coverage[id].tests.push_back(index);
    }

    // A requirement is also verified by the tests of the controls that realise it.
    for (const auto& c : file.controls) {
        for (const auto& req : c.requirements) {
            for (auto index : trace.coverage[c.id].tests)
                trace.coverage[req].tests.push_back(index);
        }
    }
    const auto judge = [&](const std::string& id, const SourceRef& at, Status status,
                           bool must_verify) {
        Coverage& cov = trace.coverage[id];
        std::set<std::size_t> unique(cov.tests.begin(), cov.tests.end());
        cov.tests.assign(unique.begin(), unique.end());
        std::string reason;
        for (auto index : cov.tests) {
            const Result& r = trace.verdicts[index].result;
            cov.passed += r.outcome == Outcome::Passed;
            cov.failed += r.outcome == Outcome::Failed;
            cov.skipped += r.outcome == Outcome::Skipped;
            cov.missing += r.outcome == Outcome::NotRun;
            if (r.outcome == Outcome::Skipped && reason.empty()) reason = r.reason;
        }
        if (status == Status::Planned) {
            cov.verdict = "planned";
            if (cov.passed > 0) {
                trace.notes.push_back(id +
                                      " is planned and has a test that passed: set it "
                                      "implemented?");
            }
            return;
        }
        cov.verdict = cov.failed > 0      ? "FAILED"
                      : cov.passed > 0    ? "verified"
                      : cov.tests.empty() ? "no test"
                                          : "not verified here";
        if (!must_verify) return;
        if (cov.tests.empty()) {
            problems.push_back({at.text(), id + " has no test: tag the tests that verify it"});
        } else if (cov.passed == 0 && cov.failed == 0) {
            problems.push_back(
                {at.text(), id + " has no test that passed in this run" +
                                (reason.empty() ? "" : " (not run here: " + reason + ")")});
        }
    };
    for (const auto& c : file.controls) judge(c.id, c.at, c.status, true);
    for (const auto& r : file.requirements) judge(r.id, r.at, r.status, r.safety);
    return trace;
}

}  // namespace exo::safety
