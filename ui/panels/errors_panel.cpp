#include "errors_panel.h"

#include "document_session.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace tp::ui {

namespace {

constexpr int kPathRole = Qt::UserRole + 1; // the full path; the column shows the file name only

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

// A row's file, line and column, for a file diagnostic and a run error alike.
QTreeWidgetItem* locatedItem(const SourceLoc& loc) {
    auto* it = new QTreeWidgetItem;
    const QString path = qs(loc.fileName());
    it->setText(ErrorsPanel::FileColumn, QFileInfo(path).fileName());
    it->setToolTip(ErrorsPanel::FileColumn, path);
    it->setData(ErrorsPanel::FileColumn, kPathRole, path);
    // Numbers as ints so that they read (and would sort) as numbers; 0 means "unknown": left blank.
    if (loc.line > 0) it->setData(ErrorsPanel::LineColumn, Qt::DisplayRole, loc.line);
    if (loc.column > 0) it->setData(ErrorsPanel::ColumnColumn, Qt::DisplayRole, loc.column);
    it->setData(ErrorsPanel::LineColumn, Qt::UserRole, loc.line);
    it->setData(ErrorsPanel::ColumnColumn, Qt::UserRole, loc.column);
    it->setTextAlignment(ErrorsPanel::LineColumn, Qt::AlignRight | Qt::AlignVCenter);
    it->setTextAlignment(ErrorsPanel::ColumnColumn, Qt::AlignRight | Qt::AlignVCenter);
    return it;
}

} // namespace

ErrorsPanel::ErrorsPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), memory_(new QLabel(this)), header_(new QLabel(this)),
      list_(new QTreeWidget(this)) {
    memory_->setWordWrap(true);
    memory_->setMargin(4);
    memory_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    header_->setWordWrap(true);
    header_->setMargin(4);
    header_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    list_->setColumnCount(5);
    list_->setHeaderLabels({tr("Severity"), tr("File"), tr("Line"), tr("Col"), tr("Message")});
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(true); // thousands of warnings must not slow the dock down
    list_->setAlternatingRowColors(true);
    list_->setWordWrap(false);
    list_->header()->setStretchLastSection(true);
    list_->header()->setSectionResizeMode(SeverityColumn, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(LineColumn, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(ColumnColumn, QHeaderView::ResizeToContents);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(memory_);
    layout->addWidget(header_);
    layout->addWidget(list_);

    connect(list_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* it) { activate(it); });
    connect(session_, &DocumentSession::diagnosticsChanged, this, &ErrorsPanel::rebuild);
    connect(session_, &DocumentSession::tickChanged, this, &ErrorsPanel::refreshRunErrors);
    rebuild();
}

int ErrorsPanel::rowCount() const {
    return list_->topLevelItemCount();
}

QString ErrorsPanel::headerText() const {
    return header_->text();
}

QString ErrorsPanel::memoryText() const {
    return memory_->text();
}

void ErrorsPanel::rebuild() {
    list_->clear();
    diagnosticRows_ = runErrorRows_ = 0;
    shownRunErrors_ = shownLastTick_ = 0;
    if (!session_->hasDocument()) {
        header_->setText(tr("No document"));
        header_->setStyleSheet({});
        memory_->hide();
        return;
    }
    const Build* b = session_->build();
    memory_->setVisible(session_->document() != nullptr);
    if (b && session_->document()) {
        QString line = qs(describeMemory(b->memory));
        if (!line.isEmpty()) line[0] = line[0].toUpper();
        memory_->setText(line);
        memory_->setStyleSheet(b->memory.kind == MemoryKind::JavaScript
                                   ? QStringLiteral("QLabel { background: #fff6d5; color: #5d4300; }")
                                   : QString());
    }
    const auto& all = session_->diagnostics().all();
    // In the order they are written (file, line, column), which is how one fixes them; the stages of
    // the build report them in another order. Unplaced ones go last.
    std::vector<std::size_t> order(all.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const SourceLoc &la = all[a].loc, &lb = all[b].loc;
        if (la.known() != lb.known()) return la.known();
        const std::string fa = la.fileName(), fb = lb.fileName();
        if (fa != fb) return fa < fb;
        return std::pair(la.line, la.column) < std::pair(lb.line, lb.column);
    });
    int errors = 0, warnings = 0;
    QList<QTreeWidgetItem*> items;
    items.reserve(static_cast<qsizetype>(all.size()));
    const QIcon errorIcon = style()->standardIcon(QStyle::SP_MessageBoxCritical);
    const QIcon warningIcon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    for (std::size_t i : order) {
        const Diagnostic& d = all[i];
        const bool isError = d.severity == Severity::Error;
        (isError ? errors : warnings)++;
        QTreeWidgetItem* it = locatedItem(d.loc);
        it->setIcon(SeverityColumn, isError ? errorIcon : warningIcon);
        it->setText(SeverityColumn, isError ? tr("error") : tr("warning"));
        it->setText(MessageColumn, qs(d.message));
        it->setData(SeverityColumn, DiagnosticIndexRole, static_cast<int>(i));
        it->setToolTip(MessageColumn, qs(d.format()));
        items.append(it);
    }
    list_->addTopLevelItems(items);
    list_->resizeColumnToContents(FileColumn);
    diagnosticRows_ = static_cast<int>(items.size());
    errors_ = errors;
    warnings_ = warnings;
    refreshRunErrors();
    updateHeader();
}

void ErrorsPanel::refreshRunErrors() {
    if (!session_->hasDocument()) return;
    const std::vector<EvalError>& all = session_->runErrors();
    const std::size_t lastTick = all.empty() ? 0 : all.back().tick;
    if (all.size() == shownRunErrors_ && lastTick == shownLastTick_) return;
    shownRunErrors_ = all.size();
    shownLastTick_ = lastTick;
    // Rebuilt as a whole: the run only grows, or a step back into history with new input cut it.
    while (list_->topLevelItemCount() > diagnosticRows_)
        delete list_->takeTopLevelItem(list_->topLevelItemCount() - 1);
    const Tree& tree = session_->tree();
    const QIcon icon = style()->standardIcon(QStyle::SP_MessageBoxCritical);
    const std::size_t first = all.size() > kMaxRunErrorRows ? all.size() - kMaxRunErrorRows : 0;
    QList<QTreeWidgetItem*> items;
    items.reserve(static_cast<qsizetype>(all.size() - first));
    for (std::size_t i = first; i < all.size(); ++i) {
        const EvalError& e = all[i];
        QTreeWidgetItem* it = locatedItem(e.loc);
        it->setIcon(SeverityColumn, icon);
        it->setText(SeverityColumn, tr("run error"));
        const QString node = e.node >= 0 && e.node < static_cast<int>(tree.nodes.size())
                                 ? qs(tree.nodes[static_cast<std::size_t>(e.node)].name)
                                 : QStringLiteral("?");
        const QString message = tr("tick %1: node `%2`: %3").arg(e.tick).arg(node, qs(e.message));
        it->setText(MessageColumn, message);
        it->setToolTip(
            MessageColumn,
            message + QStringLiteral("\n") +
                tr("The node returned its false state. Double-click to show tick %1.").arg(e.tick));
        it->setData(SeverityColumn, DiagnosticIndexRole, -1);
        it->setData(SeverityColumn, RunErrorIndexRole, static_cast<int>(i));
        items.append(it);
    }
    list_->addTopLevelItems(items);
    if (!items.isEmpty()) list_->resizeColumnToContents(FileColumn);
    runErrorRows_ = static_cast<int>(items.size());
    updateHeader();
}

void ErrorsPanel::updateHeader() {
    const int errors = errors_, warnings = warnings_;
    const QString counts = (errors == 1 ? tr("1 error") : tr("%1 errors").arg(errors)) +
                           QStringLiteral(", ") +
                           (warnings == 1 ? tr("1 warning") : tr("%1 warnings").arg(warnings));
    if (session_->runnable()) {
        const std::size_t run = session_->runErrors().size();
        header_->setText(
            QStringLiteral("\u2714 ") + tr("Ready to run") + QStringLiteral(" \u2014 ") + counts +
            (run == 0
                 ? QString()
                 : QStringLiteral(" \u00b7 ") + (run == 1 ? tr("1 evaluation error in the run")
                                                          : tr("%1 evaluation errors in the run").arg(run))));
        header_->setStyleSheet(QStringLiteral("QLabel { background: #e3f5e3; color: #1b5e20; }"));
    } else {
        // The session's sentence already says "It cannot run: …"; a bare reason gets the prefix.
        QString reason = session_->notRunnableReason();
        if (reason.isEmpty())
            reason = tr("It cannot run: the document has errors.");
        else if (!reason.contains(QStringLiteral("cannot run"), Qt::CaseInsensitive))
            reason = tr("It cannot run: %1").arg(reason);
        // The reason already counts the errors; the warnings are news.
        if (warnings > 0)
            reason +=
                QStringLiteral(" ") + (warnings == 1 ? tr("(1 warning)") : tr("(%1 warnings)").arg(warnings));
        header_->setText(QStringLiteral("\u2716 ") + reason);
        header_->setStyleSheet(QStringLiteral("QLabel { background: #fde4e4; color: #8b1a1a; }"));
    }
}

int ErrorsPanel::nodeAt(const QString& file, int line, int column) const {
    if (!session_->hasDocument() || line <= 0) return -1;
    const Tree& tree = session_->tree();
    const std::string path = file.toStdString();
    int sameLine = -1;
    auto consider = [&](const SourceLoc& loc, int node) {
        if (node < 0 || loc.line != line || loc.fileName() != path) return false;
        if (loc.column == column) return true;
        if (sameLine < 0) sameLine = node;
        return false;
    };
    // Templated nodes first: their place is where the file wrote them, which is what a user clicked.
    for (const TemplateInstance& in : tree.instances)
        if (consider(in.loc, in.rootNode)) return in.rootNode;
    for (std::size_t i = 0; i < tree.nodes.size(); ++i)
        if (consider(tree.nodes[i].loc, static_cast<int>(i))) return static_cast<int>(i);
    return sameLine;
}

void ErrorsPanel::activate(QTreeWidgetItem* item) {
    if (!item) return;
    const QString path = item->data(FileColumn, kPathRole).toString();
    const int line = item->data(LineColumn, Qt::UserRole).toInt();
    const int column = item->data(ColumnColumn, Qt::UserRole).toInt();
    emit locationActivated(path, line, column);
    const QVariant run = item->data(SeverityColumn, RunErrorIndexRole);
    if (run.isValid()) {
        // The node that threw, at the tick it threw in.
        const auto i = static_cast<std::size_t>(run.toInt());
        if (i < session_->runErrors().size()) {
            const EvalError e = session_->runErrors()[i];
            session_->jumpTo(e.tick);
            session_->select(session_->reveal(e.node));
        }
        return;
    }
    if (int node = nodeAt(path, line, column); node >= 0) session_->select(node);
}

} // namespace tp::ui
