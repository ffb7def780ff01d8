#include "canvas_view_menu.h"

#include "overview_map.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QActionGroup>
#include <QMenu>
#include <QSettings>

namespace tp::ui {
namespace {
constexpr const char* kLegendKey = "view/legend";
constexpr const char* kOverviewKey = "view/overview";
constexpr const char* kWideKey = "view/wideNodes"; // rows, column or strip
} // namespace

void addCanvasViewActions(QMenu* view, TreeCanvas* canvas) {
    QAction* legend = view->addAction(QMenu::tr("&Legend"));
    legend->setObjectName("showLegend");
    legend->setCheckable(true);
    legend->setToolTip(QMenu::tr("What the colours mean, in the canvas's corner (folded while it would hide "
                                 "nodes)"));
    legend->setChecked(QSettings().value(kLegendKey, true).toBool());
    canvas->setLegendVisible(legend->isChecked());
    QObject::connect(legend, &QAction::toggled, canvas, [canvas](bool on) {
        QSettings().setValue(kLegendKey, on);
        canvas->setLegendVisible(on);
    });

    QAction* overview = view->addAction(QMenu::tr("&Overview"));
    overview->setObjectName("showOverview");
    overview->setCheckable(true);
    overview->setToolTip(QMenu::tr("A map of the whole tree in the canvas's corner, while it does not fit"));
    overview->setChecked(QSettings().value(kOverviewKey, true).toBool());
    canvas->overview()->setEnabledByUser(overview->isChecked());
    QObject::connect(overview, &QAction::toggled, canvas, [canvas](bool on) {
        QSettings().setValue(kOverviewKey, on);
        canvas->overview()->setEnabledByUser(on);
    });

    QMenu* wide = view->addMenu(QMenu::tr("&Wide Nodes"));
    wide->setObjectName("wideNodesMenu");
    wide->setToolTipsVisible(true);
    auto* group = new QActionGroup(wide);
    const QString saved = QSettings().value(kWideKey, "rows").toString();
    struct Choice {
        const char* name;
        const char* key;
        WideNodes::Mode mode;
        const char* text;
    };
    for (const Choice& c :
         {Choice{"wideRows", "rows", WideNodes::Mode::Rows, "Children in &Wrapped Rows"},
          Choice{"wideColumn", "column", WideNodes::Mode::Column, "Children in One &Column"},
          Choice{"wideStrip", "strip", WideNodes::Mode::Strip, "Children in One &Row"}}) {
        QAction* a = wide->addAction(QMenu::tr(c.text));
        a->setObjectName(c.name);
        a->setCheckable(true);
        a->setToolTip(QMenu::tr("How a node with more than %1 children lays them out")
                          .arg(canvas->treeScene()->wideNodes().threshold));
        group->addAction(a);
        const WideNodes::Mode mode = c.mode;
        const QString key = QString::fromLatin1(c.key);
        QObject::connect(a, &QAction::triggered, canvas, [canvas, mode, key] {
            QSettings().setValue(kWideKey, key);
            WideNodes w = canvas->treeScene()->wideNodes();
            w.mode = mode;
            canvas->treeScene()->setWideNodes(w);
        });
        if (key == saved) {
            a->setChecked(true);
            WideNodes w = canvas->treeScene()->wideNodes();
            w.mode = mode;
            canvas->treeScene()->setWideNodes(w);
        }
    }
}

} // namespace tp::ui
