#include "breakpoint_menu.h"

#include <QAction>
#include <QMenu>

#include <algorithm>

namespace tp::ui {

const std::vector<std::pair<Breakpoint::Kind, QString>>& breakpointKinds() {
    static const std::vector<std::pair<Breakpoint::Kind, QString>> kinds = {
        {Breakpoint::Kind::BecomesSuccess, QObject::tr("Becomes &SUCCESS")},
        {Breakpoint::Kind::BecomesFailure, QObject::tr("Becomes &FAILURE")},
        {Breakpoint::Kind::BecomesRunning, QObject::tr("Becomes &RUNNING")},
        {Breakpoint::Kind::Changes, QObject::tr("&Changes State")},
    };
    return kinds;
}

QMenu* makeBreakpointMenu(DocumentSession* session, std::function<int()> node, QWidget* parent) {
    auto* menu = new QMenu(QObject::tr("Break &When"), parent);
    menu->setObjectName(QStringLiteral("breakWhenMenu"));
    menu->setToolTipsVisible(true);
    // Filled when it opens: the node and its breakpoints are those of that moment.
    QObject::connect(menu, &QMenu::aboutToShow, menu, [menu, session, node = std::move(node)] {
        menu->clear();
        const int n = node();
        if (!session->hasDocument() || n < 0 || n >= static_cast<int>(session->tree().nodes.size())) {
            menu->addAction(QObject::tr("Select a node first"))->setEnabled(false);
            return;
        }
        const QString name = QString::fromStdString(session->tree().nodes[static_cast<std::size_t>(n)].name);
        for (const auto& [kind, text] : breakpointKinds()) {
            Breakpoint b;
            b.node = n;
            b.kind = kind;
            QAction* a = menu->addAction(text);
            a->setCheckable(true);
            const auto& bps = session->breakpoints();
            a->setChecked(std::find(bps.begin(), bps.end(), b) != bps.end());
            a->setToolTip(
                QObject::tr("Stop Run at the tick where %1 %2").arg(name, breakpointKindName(kind)));
            QObject::connect(a, &QAction::triggered, session, [session, b](bool on) {
                if (on) {
                    session->addBreakpoint(b);
                    return;
                }
                const auto& now = session->breakpoints();
                if (auto it = std::find(now.begin(), now.end(), b); it != now.end())
                    session->removeBreakpoint(static_cast<int>(it - now.begin()));
            });
        }
    });
    return menu;
}

} // namespace tp::ui
