// Debug ▸ Memory: which memory the document runs on (SPEC §9). Automatic leaves the choice to the file
// (import.memory, the expressions); Numeric and JavaScript write the document's own `memory:` key, as one
// undoable edit, so that Save keeps the choice.
#pragma once

#include <QMenu>

namespace tp::ui {

class DocumentSession;

QMenu* makeMemoryMenu(DocumentSession* session, QWidget* parent);

} // namespace tp::ui
