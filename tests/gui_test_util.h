// Helpers shared by the GUI suites: menus opened by keys, the bundled examples, test trees, where pictures
// go, and a document's trace to compare runs by.
#pragma once

#include "build.h"
#include "executor.h"

#include <QApplication>
#include <QMenu>
#include <QTest>
#include <QDir>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <string>
#include <vector>

namespace tp::testutil {

// The popup menu that opened other than `other` (a key or a click opens menus asynchronously).
inline QMenu* popupOtherThan(QWidget* other) {
    for (int i = 0; i < 100; ++i) {
        if (auto* m = qobject_cast<QMenu*>(QApplication::activePopupWidget()); m && m != other) return m;
        QTest::qWait(20);
    }
    return nullptr;
}

// All menus closed, and `window` active again: the offscreen platform leaves a closed menu the active
// window (a window manager gives the activation back), and the window's keys need it.
inline bool menusClosed(QWidget* window) {
    for (int i = 0; i < 100 && QApplication::activePopupWidget(); ++i) QTest::qWait(20);
    if (QApplication::activePopupWidget()) return false;
    window->activateWindow();
    return QTest::qWaitForWindowActive(window);
}

// A bundled example, by its path under resources/examples.
inline QString example(const char* rel) {
    return QString(TREEPLATE_RESOURCES) + "/examples/" + rel;
}

// `count` latches side by side under one sequence: a wide tree with templated nodes away from the root.
inline QString latchesYaml(int count) {
    QString y = QStringLiteral("templates:\n"
                               "  latch:\n"
                               "    args: {required: [child]}\n"
                               "    nodes:\n"
                               "      $name: {type: skipper, children: [~mask, $child]}\n"
                               "      ~mask: {type: condition, S: __STATE__$child = SUCCESS, F: "
                               "__STATE__$child = FAILURE, R: default}\n"
                               "    children: [$child]\n"
                               "nodes:\n");
    QStringList kids;
    for (int i = 0; i < count; ++i) kids << QStringLiteral("l%1").arg(i);
    y += QStringLiteral("  root: {type: sequence, children: [%1]}\n").arg(kids.join(QStringLiteral(", ")));
    for (int i = 0; i < count; ++i) {
        y += QStringLiteral("  l%1: {type: t/latch, child: c%1}\n").arg(i);
        y += QStringLiteral("  c%1: {type: condition, S: x = %1, R: default}\n").arg(i);
    }
    return y + QStringLiteral("samples: [{x: 0}, {x: 1}, {x: 2}]\n");
}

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
