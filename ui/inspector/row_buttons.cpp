#include "row_buttons.h"

#include <QToolButton>

namespace tp::ui {

RowButtons makeRowButtons(QWidget* owner, const QString& name, const QString (&tips)[4]) {
    auto button = [&](const char* key, const QString& text, const QString& tip) {
        auto* b = new QToolButton(owner);
        b->setObjectName(name + QLatin1Char('.') + QLatin1String(key));
        b->setText(text);
        b->setToolTip(tip);
        b->setAutoRaise(true);
        return b;
    };
    return {button("add", QStringLiteral("+"), tips[0]), button("remove", QStringLiteral("\u2212"), tips[1]),
            button("up", QStringLiteral("\u2191"), tips[2]),
            button("down", QStringLiteral("\u2193"), tips[3])};
}

} // namespace tp::ui
