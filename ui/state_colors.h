// The state colours of the dock panels, the ones users know from Groot (NOTES.md): RUNNING amber,
// SUCCESS green, FAILURE red, never ticked grey. Kept in their own namespace so that they cannot clash
// with the canvas's ui/colors.h.
#pragma once

#include "state.h"

#include <QColor>
#include <QString>

namespace tp::ui::statecolors {

inline QColor color(State s) {
    switch (s) {
    case State::Running:
        return QColor(220, 140, 20);
    case State::Success:
        return QColor(51, 200, 51);
    case State::Failure:
        return QColor(250, 50, 50);
    case State::Undefined:
        break;
    }
    return QColor(160, 160, 160);
}

// Text drawn on top of color(s): white where it reads better than black.
inline QColor textOn(State s) {
    return s == State::Success ? QColor(Qt::black) : QColor(Qt::white);
}

inline QString letter(State s) {
    return QString(QChar::fromLatin1(stateLetter(s)));
}

inline QString name(State s) {
    return QString::fromLatin1(stateName(s).data(), static_cast<qsizetype>(stateName(s).size()));
}

} // namespace tp::ui::statecolors
