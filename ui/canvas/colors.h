// The canvas palette in one place (NOTES.md): Groot's state colours for borders and edges, light fills by
// node kind that never clash with them (ABTM's leaf, template and view-child colours, lightened).
#pragma once

#include "state.h"

#include <QColor>

namespace tp::ui::colors {

inline QColor state(State s) {
    switch (s) {
    case State::Running:
        return {220, 140, 20};
    case State::Success:
        return {51, 200, 51};
    case State::Failure:
        return {250, 50, 50};
    case State::Undefined:
        break;
    }
    return {158, 158, 158};
}

// Fills by kind.
inline QColor actionFill() {
    return {214, 240, 214};
}
inline QColor conditionFill() {
    return {253, 227, 192};
}
inline QColor controlFill() {
    return {255, 255, 255};
}
inline QColor templateFill() {
    return {228, 215, 245};
} // #9262d1 lightened
inline QColor viewChildFill() {
    return {254, 243, 140};
} // the paper's #fde910, lightened

// The ABTM template purple: frames of expanded instances, badges, template names.
inline QColor templateAccent() {
    return {146, 98, 209};
}
inline QColor frameFill() {
    return {146, 98, 209, 22};
}
inline QColor frameBorder() {
    return {146, 98, 209, 150};
}

// An argument slot of a template (`$child`): a stand-in, drawn faint.
inline QColor brokenFill() {
    return {255, 228, 228};
} // a child that could not be made
inline QColor placeholderFill() {
    return {244, 244, 244};
}
inline QColor placeholderText() {
    return {120, 120, 120};
}

inline QColor selection() {
    return {30, 110, 230};
}
inline QColor text() {
    return {25, 25, 25};
}
inline QColor detailText() {
    return {70, 70, 70};
}
inline QColor background() {
    return {250, 250, 250};
}

// What "not ticked in the shown tick" means on screen: the remembered colour, at this opacity.
constexpr double kDimmedOpacity = 0.45;

} // namespace tp::ui::colors
