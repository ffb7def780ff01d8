#include "find_bar.h"

#include "document_session.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QStyle>
#include <QToolButton>

namespace tp::ui {

namespace {

QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

void addIdentifiers(const std::string& text, QStringList& out) {
    if (text.empty() || text == "default") return;
    for (const std::string& id : expressionIdentifiers(text))
        if (QString q = qs(id); !out.contains(q)) out << q;
}

} // namespace

QStringList FindBar::variablesOf(const TreeNode& n) {
    QStringList out;
    if (n.type == NodeType::Condition) {
        for (const char* k : {"S", "F", "R", "expr"})
            if (const Value* v = n.fields.find(k); v && v->isScalar()) addIdentifiers(v->text(), out);
    } else if (n.type == NodeType::Action) {
        if (const Value* a = n.fields.find("assign"); a && a->isMap())
            for (const auto& e : a->entries()) {
                if (QString t = qs(e.key); !out.contains(t)) out << t;
                if (e.value.isScalar()) addIdentifiers(e.value.text(), out);
            }
        // ABTM-2's `expr: "a = b; c = d"`: each part reads as an equality, which names the same variables.
        if (const Value* x = n.fields.find("expr"); x && x->isScalar()) {
            const std::string& t = x->text();
            std::size_t start = 0;
            while (start <= t.size()) {
                std::size_t end = t.find(';', start);
                if (end == std::string::npos) end = t.size();
                addIdentifiers(t.substr(start, end - start), out);
                start = end + 1;
            }
        }
    }
    return out;
}

FindBar::FindBar(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), edit_(new QLineEdit(this)), prev_(new QToolButton(this)),
      next_(new QToolButton(this)), status_(new QLabel(this)) {
    edit_->setPlaceholderText(tr("Find node, type, template or variable"));
    edit_->setClearButtonEnabled(true);
    edit_->installEventFilter(this);
    edit_->setMinimumWidth(220);

    prev_->setArrowType(Qt::UpArrow);
    prev_->setToolTip(tr("Previous match (Shift+Enter)"));
    prev_->setAutoRaise(true);
    next_->setArrowType(Qt::DownArrow);
    next_->setToolTip(tr("Next match (Enter)"));
    next_->setAutoRaise(true);
    auto* close = new QToolButton(this);
    close->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
    close->setToolTip(tr("Close (Esc)"));
    close->setAutoRaise(true);

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setSpacing(2);
    layout->addWidget(new QLabel(tr("Find:"), this));
    layout->addWidget(edit_, 1);
    layout->addWidget(prev_);
    layout->addWidget(next_);
    layout->addWidget(status_);
    layout->addWidget(close);
    status_->setMinimumWidth(status_->fontMetrics().horizontalAdvance(QStringLiteral("0000 of 0000 ")));

    connect(edit_, &QLineEdit::textEdited, this, [this] { search(true); });
    // Programmatic changes (setText) search too, without jumping: only typing moves the selection.
    connect(edit_, &QLineEdit::textChanged, this, [this] {
        if (!edit_->isModified()) search(false);
    });
    connect(prev_, &QToolButton::clicked, this, &FindBar::findPrevious);
    connect(next_, &QToolButton::clicked, this, &FindBar::findNext);
    connect(close, &QToolButton::clicked, this, [this] {
        hide();
        emit closed();
    });
    // The index is made when searching: an edit of a big tree need not wait for it while the bar is closed.
    connect(session_, &DocumentSession::documentChanged, this, [this] {
        indexDirty_ = true;
        if (!edit_->text().trimmed().isEmpty())
            search(false); // keeps the search
        else
            matches_.clear();
    });
    updateStatus();
}

std::vector<int> FindBar::matches() const {
    std::vector<int> out;
    out.reserve(matches_.size());
    for (const Match& m : matches_) out.push_back(m.node);
    return out;
}

void FindBar::rebuildIndex() {
    indexDirty_ = false;
    index_.clear();
    if (!session_->hasDocument()) return;
    const Tree& tree = session_->tree();
    const int n = static_cast<int>(tree.nodes.size());
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    std::vector<int> order;
    order.reserve(static_cast<std::size_t>(n));
    // Depth first from the root, children in order (iteratively: trees can be deep).
    std::vector<int> stack;
    if (tree.root >= 0 && tree.root < n) stack.push_back(tree.root);
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        if (i < 0 || i >= n || seen[static_cast<std::size_t>(i)]) continue;
        seen[static_cast<std::size_t>(i)] = 1;
        order.push_back(i);
        const auto& ch = tree.nodes[static_cast<std::size_t>(i)].children;
        for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
    }
    for (int i = 0; i < n; ++i)
        if (!seen[static_cast<std::size_t>(i)]) order.push_back(i); // unreachable (e.g. a broken file)
    index_.reserve(order.size());
    for (int i : order) {
        const TreeNode& node = tree.nodes[static_cast<std::size_t>(i)];
        Entry e;
        e.node = i;
        e.name = qs(node.name).toLower();
        e.type = qs(nodeTypeName(node.type));
        QStringList templ;
        for (int inst : tree.instancesRootedAt(i))
            templ << QStringLiteral("t/") + qs(tree.instances[static_cast<std::size_t>(inst)].templateName);
        e.templ = templ.join(QLatin1Char(' ')).toLower();
        e.vars = variablesOf(node);
        for (const QString& v : e.vars) e.varsLower << v.toLower();
        index_.push_back(std::move(e));
    }
}

void FindBar::search(bool jump) {
    if (indexDirty_) rebuildIndex();
    matches_.clear();
    current_ = -1;
    const QString needle = edit_->text().trimmed().toLower();
    if (!needle.isEmpty())
        for (const Entry& e : index_) {
            QString why;
            if (e.name.contains(needle))
                why = tr("name");
            else if (e.templ.contains(needle))
                why = tr("templated node");
            else if (e.type.contains(needle))
                why = tr("type %1").arg(e.type);
            else
                for (qsizetype k = 0; k < e.varsLower.size(); ++k)
                    if (e.varsLower[k].contains(needle)) {
                        why = tr("uses %1").arg(e.vars[k]);
                        break;
                    }
            if (!why.isEmpty()) matches_.push_back({e.node, why, e.name.contains(needle)});
        }
    if (jump && !matches_.empty())
        go(0);
    else
        updateStatus();
}

void FindBar::go(int i) {
    if (matches_.empty()) return;
    const int n = matchCount();
    current_ = ((i % n) + n) % n; // wraps both ways
    const int node = matches_[static_cast<std::size_t>(current_)].node;
    updateStatus();
    session_->select(node);
    emit matchActivated(node);
}

void FindBar::findNext() {
    go(current_ < 0 ? 0 : current_ + 1);
}

void FindBar::findPrevious() {
    go(current_ < 0 ? matchCount() - 1 : current_ - 1);
}

void FindBar::activate() {
    show();
    raise();
    edit_->setFocus(Qt::ShortcutFocusReason);
    edit_->selectAll();
}

QString FindBar::statusText() const {
    return status_->text();
}

void FindBar::updateStatus() {
    const bool none = !edit_->text().trimmed().isEmpty() && matches_.empty();
    prev_->setEnabled(!matches_.empty());
    next_->setEnabled(!matches_.empty());
    // A search that finds nothing tints the field, as browsers do.
    edit_->setStyleSheet(none ? QStringLiteral("QLineEdit { background: #fde4e4; }") : QString());
    if (edit_->text().trimmed().isEmpty()) {
        status_->clear();
        status_->setToolTip({});
    } else if (none) {
        status_->setText(tr("No matches"));
        status_->setToolTip({});
    } else if (current_ < 0) {
        status_->setText(matchCount() == 1 ? tr("1 match") : tr("%1 matches").arg(matchCount()));
        status_->setToolTip({});
    } else {
        const Match& m = matches_[static_cast<std::size_t>(current_)];
        QString text = tr("%1 of %2").arg(current_ + 1).arg(matchCount());
        // Say why a node matched when its name does not show it (a type, template or variable).
        if (!m.byName) text += QStringLiteral(" · ") + m.why;
        status_->setText(text);
        const QString name = session_->hasDocument()
                                 ? qs(session_->tree().nodes[static_cast<std::size_t>(m.node)].name)
                                 : QString();
        status_->setToolTip(tr("%1 (%2)").arg(name, m.why));
    }
}

bool FindBar::eventFilter(QObject* watched, QEvent* event) {
    if (watched == edit_ && event->type() == QEvent::KeyPress) {
        auto* k = static_cast<QKeyEvent*>(event);
        if (k->key() == Qt::Key_Return || k->key() == Qt::Key_Enter) {
            if (k->modifiers() & Qt::ShiftModifier)
                findPrevious();
            else
                findNext();
            return true;
        }
        if (k->key() == Qt::Key_Escape) {
            hide();
            emit closed();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace tp::ui
