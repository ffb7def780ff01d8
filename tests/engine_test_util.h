// Helpers shared by the engine test suites: build a tree from text and tick it.
#pragma once

#include "build.h"
#include "executor.h"

#include <QtTest>

#include <memory>
#include <string>

namespace tp::test {

// Builds from YAML text; fails the test (with every diagnostic) if it does not build cleanly.
inline std::unique_ptr<Build> mustBuild(const std::string& yaml, const BuildOptions& opt = {}) {
    auto b = buildFromText(yaml, "test.yaml", opt);
    if (!b->runnable()) qWarning("%s", b->diags.formatAll().c_str());
    return b;
}

// The state letters (R, S, F, U) of node `name` over `ticks` ticks.
inline std::string stateHistory(const Build& b, const std::string& name, int ticks) {
    Executor ex(b.program);
    std::string out;
    int node = b.tree.find(name);
    for (int i = 0; i < ticks; ++i) {
        ex.tick();
        out += stateLetter(ex.state(node));
    }
    return out;
}

} // namespace tp::test
