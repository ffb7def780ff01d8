#include "library_panel.h"

#include "colors.h"
#include "document_session.h"
#include "template_signature.h"
#include "tree_canvas.h"

#include <QHeaderView>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QPainter>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace tp::ui {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

// A list whose entries drag as node types onto the canvas.
class TypeList : public QTreeWidget {
  public:
    using QTreeWidget::QTreeWidget;

  protected:
    QStringList mimeTypes() const override { return {QString::fromLatin1(TreeCanvas::kTypeMime)}; }
    QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override {
        if (items.isEmpty() || items.first()->data(0, LibraryPanel::TypeRole).toString().isEmpty())
            return nullptr;
        auto* m = new QMimeData;
        const QString type = items.first()->data(0, LibraryPanel::TypeRole).toString();
        m->setData(QString::fromLatin1(TreeCanvas::kTypeMime), type.toUtf8());
        m->setText(type);
        return m;
    }
};

QIcon swatch(const QColor& fill, const QColor& border) {
    QPixmap pm(14, 14);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(border, 1.5));
    p.setBrush(fill);
    p.drawRoundedRect(QRectF(1.5, 1.5, 11, 11), 3, 3);
    return QIcon(pm);
}

} // namespace

LibraryPanel::LibraryPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), search_(new QLineEdit(this)), list_(new TypeList(this)) {
    search_->setObjectName("quickAdd");
    search_->setPlaceholderText(tr("Add a node: type a few letters, Enter"));
    search_->setClearButtonEnabled(true);
    list_->setObjectName("libraryList");
    list_->setColumnCount(2);
    list_->setHeaderLabels({tr("Node type or template"), tr("Arguments (* required)")});
    list_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    list_->setDragEnabled(true);
    list_->setDragDropMode(QAbstractItemView::DragOnly);
    list_->setContextMenuPolicy(Qt::CustomContextMenu);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(search_);
    layout->addWidget(list_, 1);

    connect(search_, &QLineEdit::textChanged, this, &LibraryPanel::applyFilter);
    connect(search_, &QLineEdit::returnPressed, this, [this] {
        if (const QString t = firstMatch(); !t.isEmpty()) {
            emit addRequested(t);
            search_->clear();
        }
    });
    connect(list_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* it) {
        if (const QString t = it->data(0, TypeRole).toString(); !t.isEmpty()) emit addRequested(t);
    });
    connect(list_, &QWidget::customContextMenuRequested, this, &LibraryPanel::showMenu);
    connect(session_, &DocumentSession::documentChanged, this, &LibraryPanel::rebuild);
    rebuild();
}

std::vector<LibraryPanel::Row> LibraryPanel::templateRows() const {
    std::vector<Row> rows;
    const Build* b = session_->build();
    if (!b) return rows;
    const Document* doc = session_->document();
    // A file that does not read has no library of its own: what every document can use is still there.
    const TemplateLibrary& library = doc ? b->library.templates : builtinTemplates();
    for (const TemplateDecl* t : library.all()) {
        Row r;
        r.own = doc && doc->findTemplate(t->name) && !t->builtin;
        r.builtin = t->builtin;
        r.name = qs(t->name);
        // Its arguments, then what its comment says first (as the node types have their description).
        r.signature = qs(signatureText(templateArguments(*t)));
        if (const QString about = qs(t->comment).section(u'\n', 0, 0).trimmed(); !about.isEmpty())
            r.signature += (r.signature.isEmpty() ? QString() : QStringLiteral("  ·  ")) + about;
        r.tip = QStringLiteral("<b>t/%1</b>").arg(r.name.toHtmlEscaped());
        if (!t->comment.empty()) r.tip += "<br>" + qs(t->comment).toHtmlEscaped().replace('\n', "<br>");
        r.tip += "<br>" + tr("from %1").arg(qs(library.originOf(t->name)).toHtmlEscaped());
        rows.push_back(std::move(r));
    }
    return rows;
}

void LibraryPanel::rebuild() {
    // Most edits leave the templates as they were: then the list stays (its scroll place, selection and
    // search with it) and costs nothing to redraw.
    std::vector<Row> rows = templateRows();
    if (list_->topLevelItemCount() > 0 && rows == shown_) return;
    shown_ = rows;
    list_->clear();
    auto group = [this](const QString& title) {
        auto* g = new QTreeWidgetItem(list_, {title});
        g->setFlags(Qt::ItemIsEnabled);
        QFont f = g->font(0);
        f.setBold(true);
        g->setFont(0, f);
        g->setExpanded(true);
        return g;
    };
    QTreeWidgetItem* primary = group(tr("Node types"));
    struct P {
        const char* type;
        const char* what;
        QColor fill;
    };
    const P types[] = {{"sequence", "->  ticks children in order until one is not S", colors::controlFill()},
                       {"selector", "?  ticks children in order until one is not F", colors::controlFill()},
                       {"skipper", "=>  ticks children in order until one is not R", colors::controlFill()},
                       {"parallel", "=  ticks every child", colors::controlFill()},
                       {"action", "assigns variables, returns S", colors::actionFill()},
                       {"condition", "returns S, F or R from expressions", colors::conditionFill()}};
    for (const P& p : types) {
        auto* it = new QTreeWidgetItem(primary, {QString::fromLatin1(p.type), QString::fromLatin1(p.what)});
        it->setIcon(0, swatch(p.fill, colors::state(State::Undefined)));
        it->setData(0, TypeRole, QString::fromLatin1(p.type));
        it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    }
    QTreeWidgetItem* own = nullptr;
    QTreeWidgetItem* other = nullptr;
    QTreeWidgetItem* builtin = nullptr;
    for (const Row& r : rows) {
        QTreeWidgetItem*& g = r.own ? own : r.builtin ? builtin : other;
        if (!g)
            g = group(r.own       ? tr("Templates of this file")
                      : r.builtin ? tr("Built-in templates")
                                  : tr("Imported templates"));
        auto* it = new QTreeWidgetItem(g, {r.name, r.signature});
        it->setIcon(0, swatch(colors::templateFill(), colors::templateAccent()));
        it->setData(0, TypeRole, "t/" + r.name);
        it->setData(0, TemplateRole, r.name);
        it->setData(0, OwnRole, r.own);
        it->setToolTip(0, r.tip);
        it->setToolTip(1, r.tip);
        it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    }
    list_->expandAll();
    applyFilter();
}

void LibraryPanel::applyFilter() {
    const QString f = search_->text().trimmed();
    for (int g = 0; g < list_->topLevelItemCount(); ++g) {
        QTreeWidgetItem* group = list_->topLevelItem(g);
        int shown = 0;
        for (int i = 0; i < group->childCount(); ++i) {
            QTreeWidgetItem* it = group->child(i);
            const bool match = f.isEmpty() || it->text(0).contains(f, Qt::CaseInsensitive);
            it->setHidden(!match);
            shown += match;
        }
        group->setHidden(shown == 0);
    }
}

QString LibraryPanel::firstMatch() const {
    const QString f = search_->text().trimmed();
    QString contains;
    // A name that starts with the text wins over one that only contains it ("seq" → sequence, not
    // sequence_star's other matches).
    for (int g = 0; g < list_->topLevelItemCount(); ++g) {
        QTreeWidgetItem* group = list_->topLevelItem(g);
        for (int i = 0; i < group->childCount(); ++i) {
            QTreeWidgetItem* it = group->child(i);
            if (it->isHidden()) continue;
            if (f.isEmpty() || it->text(0).startsWith(f, Qt::CaseInsensitive))
                return it->data(0, TypeRole).toString();
            if (contains.isEmpty()) contains = it->data(0, TypeRole).toString();
        }
    }
    return contains;
}

void LibraryPanel::focusSearch() {
    search_->setFocus(Qt::ShortcutFocusReason);
    search_->selectAll();
}

void LibraryPanel::showMenu(const QPoint& pos) {
    QTreeWidgetItem* it = list_->itemAt(pos);
    if (!it || it->data(0, TypeRole).toString().isEmpty()) return;
    QMenu menu(this);
    const QString type = it->data(0, TypeRole).toString();
    menu.addAction(tr("Add under the selected node"), this, [this, type] { emit addRequested(type); });
    const QString name = it->data(0, TemplateRole).toString();
    if (!name.isEmpty()) {
        menu.addAction(tr("Open template"), this, [this, name] { emit openTemplateRequested(name); });
        QAction* rename = menu.addAction(tr("Rename template…"), this,
                                         [this, name] { emit renameTemplateRequested(name); });
        rename->setEnabled(it->data(0, OwnRole).toBool());
    }
    menu.exec(list_->viewport()->mapToGlobal(pos));
}

} // namespace tp::ui
