// View menu entries for how the canvas draws a big tree: View ▸ Overview (the corner map) and View ▸ Wide
// Nodes (wrapped rows, one column, or one row). Both are remembered across sessions (QSettings).
#pragma once

class QMenu;

namespace tp::ui {

class TreeCanvas;

// Adds the entries to `view`; their actions carry object names (showOverview, wideRows, wideColumn,
// wideStrip).
void addCanvasViewActions(QMenu* view, TreeCanvas* canvas);

} // namespace tp::ui
