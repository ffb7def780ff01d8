// View menu entries for what the canvas draws besides the tree and how it draws a big one: View ▸ Legend,
// View ▸ Overview (the corner map) and View ▸ Wide Nodes (wrapped rows, one column, or one row). All are
// remembered across sessions (QSettings).
#pragma once

class QMenu;

namespace tp::ui {

class TreeCanvas;

// Adds the entries to `view`; their actions carry object names (showLegend, showOverview, wideRows,
// wideColumn, wideStrip).
void addCanvasViewActions(QMenu* view, TreeCanvas* canvas);

} // namespace tp::ui
