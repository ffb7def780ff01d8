#include "app_icon.h"

// The resources of a static library are linked only when something asks for them by name; Q_INIT_RESOURCE
// must be called outside any namespace.
static void initIconResources() {
    Q_INIT_RESOURCE(treeplate_icons);
}

namespace tp::ui {

QIcon appIcon() {
    static const QIcon icon = [] {
        initIconResources();
        QIcon i;
        for (int size : {16, 22, 24, 32, 48, 64, 128, 256})
            i.addFile(QStringLiteral(":/icons/treeplate-%1.png").arg(size), QSize(size, size));
        return i;
    }();
    return icon;
}

} // namespace tp::ui
