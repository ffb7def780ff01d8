// State colours and labels for the dock panels: the canvas palette (ui/canvas/colors.h, Groot's colours) plus
// the text helpers the panels need.
#pragma once

#include "colors.h"
#include "state.h"

#include <QColor>
#include <QString>

namespace tp::ui::statecolors {

// The canvas palette is the one source of these colours.
inline QColor color(State s) {
    return colors::state(s);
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
