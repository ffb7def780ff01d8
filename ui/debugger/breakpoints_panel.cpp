#include "breakpoints_panel.h"

#include "breakpoint_menu.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPainter>
#include <QPixmap>
#include <QShortcut>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace tp::ui {

namespace {

constexpr int kIndexRole = Qt::UserRole + 1; // index into session->breakpoints()

// The short form of the list ("becomes S"); the menu spells the state out.
QString shortKind(Breakpoint::Kind k) {
    switch (k) {
    case Breakpoint::Kind::BecomesSuccess:
        return QObject::tr("becomes S");
    case Breakpoint::Kind::BecomesFailure:
        return QObject::tr("becomes F");
    case Breakpoint::Kind::BecomesRunning:
        return QObject::tr("becomes R");
    case Breakpoint::Kind::Changes:
        break;
    }
    return QObject::tr("changes");
}

// The red dot debuggers mark breakpoints with.
const QIcon& breakpointIcon() {
    static const QIcon icon = [] {
        QPixmap pm(12, 12);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(QColor(150, 20, 20));
        p.setBrush(QColor(220, 40, 40));
        p.drawEllipse(QRectF(1.5, 1.5, 9, 9));
        return QIcon(pm);
    }();
    return icon;
}

} // namespace

BreakpointsPanel::BreakpointsPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), list_(new QListWidget(this)), add_(new QToolButton(this)),
      remove_(new QToolButton(this)), hint_(new QLabel(this)) {
    add_->setText(tr("Add for selected node"));
    add_->setToolTip(tr("Stop Run at the tick where the selected node's state does this"));
    add_->setPopupMode(QToolButton::InstantPopup);
    add_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto* menu = new QMenu(add_);
    for (const auto& [kind, text] : breakpointKinds()) {
        const Breakpoint::Kind k = kind;
        menu->addAction(text, this, [this, k] { addForSelectedNode(k); });
    }
    add_->setMenu(menu);

    remove_->setText(tr("Remove"));
    remove_->setToolTip(tr("Remove the selected breakpoints (Delete)"));
    connect(remove_, &QToolButton::clicked, this, &BreakpointsPanel::removeSelected);

    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    auto* del = new QShortcut(QKeySequence::Delete, list_, nullptr, nullptr, Qt::WidgetShortcut);
    connect(del, &QShortcut::activated, this, &BreakpointsPanel::removeSelected);
    connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* it) {
        const int i = it->data(kIndexRole).toInt();
        if (i >= 0 && i < static_cast<int>(session_->breakpoints().size()))
            session_->select(session_->breakpoints()[static_cast<std::size_t>(i)].node);
    });
    connect(list_, &QListWidget::itemSelectionChanged, this, &BreakpointsPanel::updateButtons);

    hint_->setWordWrap(true);
    hint_->setMargin(2);
    hint_->setStyleSheet(QStringLiteral("QLabel { color: #666; }"));

    auto* bar = new QHBoxLayout;
    bar->addWidget(add_);
    bar->addWidget(remove_);
    bar->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(bar);
    layout->addWidget(list_, 1);
    layout->addWidget(hint_);

    connect(session_, &DocumentSession::breakpointsChanged, this, &BreakpointsPanel::rebuild);
    connect(session_, &DocumentSession::documentChanged, this, &BreakpointsPanel::rebuild);
    connect(session_, &DocumentSession::selectionChanged, this, &BreakpointsPanel::updateButtons);
    rebuild();
}

int BreakpointsPanel::rowCount() const {
    return list_->count();
}

QString BreakpointsPanel::rowText(int row) const {
    const QListWidgetItem* it = list_->item(row);
    return it ? it->text() : QString();
}

void BreakpointsPanel::rebuild() {
    list_->clear();
    const auto& bps = session_->breakpoints();
    const Tree* tree = session_->hasDocument() ? &session_->tree() : nullptr;
    for (std::size_t i = 0; i < bps.size(); ++i) {
        const Breakpoint& b = bps[i];
        const bool known = tree && b.node >= 0 && b.node < static_cast<int>(tree->nodes.size());
        QString text = (known ? QString::fromStdString(tree->nodes[static_cast<std::size_t>(b.node)].name)
                              : tr("(node %1)").arg(b.node)) +
                       QStringLiteral(" \u2014 ") + shortKind(b.kind);
        auto* it = new QListWidgetItem(list_);
        if (b.hitTick > 0) {
            text += QStringLiteral("   \u25c0 ") + tr("hit at tick %1").arg(b.hitTick);
            QFont f = it->font();
            f.setBold(true);
            it->setFont(f);
            it->setBackground(QColor(255, 236, 179));
        }
        it->setText(text);
        it->setData(kIndexRole, static_cast<int>(i));
        it->setIcon(breakpointIcon());
        it->setToolTip(tr("Double-click to select the node"));
    }
    updateButtons();
}

void BreakpointsPanel::updateButtons() {
    const int node = session_->selectedNode();
    const bool has =
        session_->hasDocument() && node >= 0 && node < static_cast<int>(session_->tree().nodes.size());
    add_->setEnabled(has);
    remove_->setEnabled(!list_->selectedItems().isEmpty());
    if (list_->count() == 0)
        hint_->setText(has ? tr("No breakpoints. Add one for %1 with the button above.")
                                 .arg(QString::fromStdString(
                                     session_->tree().nodes[static_cast<std::size_t>(node)].name))
                           : tr("No breakpoints. Select a node, then add one with the button above."));
    else
        hint_->setText(tr("Run stops at the tick where a breakpoint fires."));
}

void BreakpointsPanel::addForSelectedNode(Breakpoint::Kind kind) {
    const int node = session_->selectedNode();
    if (!session_->hasDocument() || node < 0 || node >= static_cast<int>(session_->tree().nodes.size()))
        return;
    Breakpoint b;
    b.node = node;
    b.kind = kind;
    const auto& bps = session_->breakpoints();
    if (std::find(bps.begin(), bps.end(), b) != bps.end()) return; // one of each is enough
    session_->addBreakpoint(b);
}

void BreakpointsPanel::removeSelected() {
    std::vector<int> rows;
    for (const QListWidgetItem* it : list_->selectedItems()) rows.push_back(it->data(kIndexRole).toInt());
    if (rows.empty() && list_->currentItem()) rows.push_back(list_->currentItem()->data(kIndexRole).toInt());
    // Highest first, so that the indices still to remove stay valid.
    std::sort(rows.rbegin(), rows.rend());
    if (rows.empty()) return;
    for (int i : rows) session_->removeBreakpoint(i);
    // Keep a row selected so that pressing Delete again goes on removing.
    if (list_->count() > 0) {
        list_->setCurrentRow(std::min(rows.back(), list_->count() - 1));
        list_->currentItem()->setSelected(true);
    }
}

} // namespace tp::ui
