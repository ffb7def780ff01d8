// Treeplate's icon (resources/icons/treeplate.svg, rendered to PNG sizes) and its desktop entry's id.
#pragma once

#include <QIcon>
#include <QString>

namespace tp::ui {

// The reverse-DNS id of the desktop entry and AppStream file (resources/packaging/), so the task bar matches the
// window with its entry.
inline const QString kDesktopId = QStringLiteral("io.github.treeplate.Treeplate");

// The icon in every size it is rendered in (16 to 256 pixels).
QIcon appIcon();

} // namespace tp::ui
