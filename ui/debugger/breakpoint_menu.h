// "Break When": one node's breakpoints as a menu of checkable conditions (becomes SUCCESS, FAILURE,
// RUNNING, changes state). Checking one adds that breakpoint, unchecking removes it; the Breakpoints dock
// lists them. The canvas's context menu has it for the node clicked, the Debug menu for the selected one.
#pragma once

#include "document_session.h"

#include <QString>

#include <functional>
#include <utility>
#include <vector>

class QMenu;
class QWidget;

namespace tp::ui {

// The conditions a breakpoint can have, with their menu texts (with mnemonics), in menu order.
const std::vector<std::pair<Breakpoint::Kind, QString>>& breakpointKinds();

// A "Break When" menu (object name "breakWhenMenu") filled each time it opens for the node `node()`
// returns then (-1: none, the menu says to select one).
QMenu* makeBreakpointMenu(DocumentSession* session, std::function<int()> node, QWidget* parent);

} // namespace tp::ui
