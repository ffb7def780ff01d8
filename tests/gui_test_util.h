// Helpers shared by the GUI suites: where pictures go, and a document's trace to compare runs by.
#pragma once

#include "build.h"
#include "executor.h"

#include <QApplication>
#include <QDir>
#include <QString>
#include <QWidget>

#include <string>
#include <vector>

namespace tp::testutil {

// $TREEPLATE_ARTIFACTS, default <tmp>/treeplate-artifacts (created).
inline QString artifactsDir() {
    QString dir = qEnvironmentVariable("TREEPLATE_ARTIFACTS", QDir::tempPath() + "/treeplate-artifacts");
    QDir().mkpath(dir);
    return dir;
}

inline bool savePng(QWidget* w, const QString& name) {
    QApplication::processEvents();
    return w->grab().save(artifactsDir() + "/" + name + ".png");
}

// The states of `nodes` in each of `ticks` ticks of the document `yaml` ("name=state " per node).
inline std::vector<std::string> trace(const QString& yaml, const std::vector<std::string>& nodes, int ticks) {
    auto b = buildFromText(yaml.toStdString(), "/tmp/trace.yaml");
    std::vector<std::string> out;
    if (!b->runnable()) return {"not runnable: " + b->diags.formatAll()};
    Executor ex(b->program);
    for (int t = 0; t < ticks; ++t) {
        ex.tick();
        std::string line;
        for (const std::string& n : nodes)
            line += n + "=" + std::to_string(int(ex.state(b->tree.find(n)))) + " ";
        out.push_back(line);
    }
    return out;
}

} // namespace tp::testutil
