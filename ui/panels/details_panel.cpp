#include "details_panel.h"

#include "document_session.h"
#include "find_bar.h"
#include "state_colors.h"
#include "value_text.h"

#include <QFileInfo>
#include <QScrollBar>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>

namespace tp::ui {

namespace {

QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}
QString esc(const QString& s) {
    return s.toHtmlEscaped();
}
QString esc(std::string_view s) {
    return qs(s).toHtmlEscaped();
}

// A field value in YAML flow style: `x = 1`, `[a, b]`, `{a: 1}`.
QString flow(const Value& v) {
    switch (v.kind()) {
    case Value::Kind::Null:
        return QStringLiteral("~");
    case Value::Kind::Scalar:
        return qs(v.text());
    case Value::Kind::List: {
        QStringList parts;
        for (const Value& i : v.items()) parts << flow(i);
        return QStringLiteral("[") + parts.join(QStringLiteral(", ")) + QStringLiteral("]");
    }
    case Value::Kind::Map: {
        QStringList parts;
        for (const auto& e : v.entries()) parts << qs(e.key) + QStringLiteral(": ") + flow(e.value);
        return QStringLiteral("{") + parts.join(QStringLiteral(", ")) + QStringLiteral("}");
    }
    }
    return {};
}

// A state as a coloured letter (or word); the spaces keep the letters apart in the plain text too.
QString badge(State s, const QString& text, bool current = false) {
    const QColor bg = statecolors::color(s), fg = statecolors::textOn(s);
    QString inner = QStringLiteral("&nbsp;") + esc(text) + QStringLiteral("&nbsp;");
    if (current) inner = QStringLiteral("<b><u>") + inner + QStringLiteral("</u></b>");
    return QStringLiteral("<span style=\"background-color:%1; color:%2;\">%3</span>")
        .arg(bg.name(), fg.name(), inner);
}

QString place(const SourceLoc& loc) {
    if (!loc.known()) return {};
    QString s = QFileInfo(qs(loc.fileName())).fileName() + QLatin1Char(':') + QString::number(loc.line);
    if (loc.column > 0) s += QLatin1Char(':') + QString::number(loc.column);
    return s;
}

QString nodeList(const Tree& tree, const std::vector<int>& nodes, int limit = 12) {
    QStringList names;
    for (int i : nodes) {
        if (static_cast<int>(names.size()) == limit) {
            names << QStringLiteral("\u2026");
            break;
        }
        if (i >= 0 && i < static_cast<int>(tree.nodes.size()))
            names << qs(tree.nodes[static_cast<std::size_t>(i)].name);
    }
    return names.join(QStringLiteral(", "));
}

class Html {
  public:
    void heading(const QString& text) {
        close();
        out_ += QStringLiteral("<p style=\"margin-top:8px; margin-bottom:2px;\"><b>%1</b></p>").arg(text);
    }
    // A label and an HTML value; the label ends with ':' so that the plain text reads "Type: skipper".
    void row(const QString& label, const QString& valueHtml) {
        if (!open_) out_ += QStringLiteral("<table cellspacing=\"0\" cellpadding=\"1\">"), open_ = true;
        out_ += QStringLiteral("<tr><td style=\"color:#555; padding-right:8px;\">%1:</td><td>%2</td></tr>")
                    .arg(esc(label), valueHtml);
    }
    void paragraph(const QString& html) {
        close();
        out_ += QStringLiteral("<p>%1</p>").arg(html);
    }
    QString finish() {
        close();
        return out_;
    }

  private:
    void close() {
        if (open_) out_ += QStringLiteral("</table>"), open_ = false;
    }
    QString out_;
    bool open_ = false;
};

} // namespace

DetailsPanel::DetailsPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), browser_(new QTextBrowser(this)) {
    browser_->setOpenLinks(false);
    browser_->setFrameShape(QFrame::NoFrame);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(browser_);
    for (auto sig :
         {&DocumentSession::documentChanged, &DocumentSession::tickChanged, &DocumentSession::viewChanged})
        connect(session_, sig, this, &DetailsPanel::refresh);
    connect(session_, &DocumentSession::selectionChanged, this, &DetailsPanel::refresh);
    refresh();
}

QString DetailsPanel::text() const {
    ensureFresh();
    return browser_->toPlainText();
}

void DetailsPanel::refresh() {
    dirty_ = true;
    // A dock behind another tab may still count as visible: what matters is whether any of it is on screen.
    if (isVisible() && !visibleRegion().isEmpty()) rebuild();
}

void DetailsPanel::catchUp() {
    ensureFresh();
}

void DetailsPanel::ensureFresh() const {
    if (dirty_) const_cast<DetailsPanel*>(this)->rebuild();
}

void DetailsPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    ensureFresh();
}

void DetailsPanel::rebuild() {
    dirty_ = false;
    const int n = session_->hasDocument() ? session_->selectedNode() : -1;
    if (n < 0 || n >= static_cast<int>(session_->tree().nodes.size())) {
        html_ = QStringLiteral("<p style=\"color:#777;\">%1</p>")
                    .arg(tr("No node selected. Click a node in the tree, or find one with Ctrl+F."));
        browser_->setHtml(html_);
        shownNode_ = -1;
        return;
    }
    const Tree& tree = session_->tree();
    const TreeNode& node = tree.nodes[static_cast<std::size_t>(n)];
    const std::vector<int> rooted = tree.instancesRootedAt(n);
    const std::size_t tick = session_->shownTick();
    Html h;

    // Title: a hidden templated node is drawn as the templated node, so it is named as one.
    QString title = QStringLiteral("<span style=\"font-size:large;\"><b>%1</b></span>").arg(esc(node.name));
    if (!rooted.empty())
        title += QStringLiteral(" &nbsp;<span style=\"color:#6a3fb0;\">t/%1</span>")
                     .arg(esc(tree.instances[static_cast<std::size_t>(rooted.front())].templateName));
    h.paragraph(title);

    const std::string_view sym = nodeTypeSymbol(node.type);
    h.row(tr("Type"),
          esc(nodeTypeName(node.type)) + (sym.empty() ? QString() : QStringLiteral(" &nbsp;") + esc(sym)));
    const State state = session_->shownState(n);
    QString reached;
    if (tick == 0)
        reached = tr("tick 0: not ticked yet");
    else if (session_->tickedInShownTick(n))
        reached = tr("ticked in tick %1").arg(tick);
    else
        reached = tr("not ticked in tick %1: keeps its last state").arg(tick);
    h.row(tr("State"), badge(state, statecolors::name(state)) + QStringLiteral(" &nbsp;") + esc(reached));

    // History: oldest first, the shown tick last (underlined).
    const std::vector<State> hist = session_->stateHistory(n, kHistoryLength);
    const long long first = static_cast<long long>(tick) - static_cast<long long>(hist.size()) + 1;
    QStringList letters;
    long long firstShown = -1;
    for (std::size_t k = 0; k < hist.size(); ++k) {
        const long long t = first + static_cast<long long>(k);
        if (t < 0) continue; // nothing before the initial memory
        if (firstShown < 0) firstShown = t;
        letters << badge(hist[k], statecolors::letter(hist[k]), k + 1 == hist.size());
    }
    if (letters.isEmpty())
        h.row(tr("History"), esc(tr("no ticks yet")));
    else
        h.row(tr("History"), letters.join(QStringLiteral(" ")) +
                                 QStringLiteral(" &nbsp;<span style=\"color:#777;\">%1</span>")
                                     .arg(esc(firstShown == static_cast<long long>(tick)
                                                  ? tr("tick %1").arg(tick)
                                                  : tr("ticks %1\u2013%2").arg(firstShown).arg(tick))));

    if (!node.children.empty()) h.row(tr("Children"), esc(nodeList(tree, node.children)));

    // JavaScript memory: the ticks (up to the shown one) in which its condition or action threw.
    if (const std::vector<EvalError> errors = session_->nodeErrors(n); !errors.empty()) {
        h.heading(tr("Evaluation errors (%1)").arg(errors.size()));
        const std::size_t first = errors.size() > kMaxErrorsShown ? errors.size() - kMaxErrorsShown : 0;
        if (first > 0) h.paragraph(esc(tr("\u2026 %1 earlier ones not shown").arg(first)));
        for (std::size_t i = first; i < errors.size(); ++i) {
            const EvalError& e = errors[i];
            QString msg = QStringLiteral("<span style=\"color:#8b1a1a;\">%1</span>").arg(esc(e.message));
            if (const QString p = place(e.loc); !p.isEmpty())
                msg += QStringLiteral(" <span style=\"color:#777;\">(%1)</span>").arg(esc(p));
            if (e.tick == tick) msg = QStringLiteral("<b>%1</b>").arg(msg);
            h.row(tr("tick %1").arg(e.tick), msg);
        }
    }

    // Fields as substituted; children and type are shown above.
    bool anyField = false;
    for (const auto& e : node.fields.entries()) {
        if (e.key == "type" || e.key == "children") continue;
        if (!anyField) h.heading(tr("Fields")), anyField = true;
        if (e.key == "assign" && e.value.isMap()) {
            QStringList lines;
            for (const auto& a : e.value.entries())
                lines << esc(qs(a.key) + QStringLiteral(" = ") + flow(a.value));
            h.row(qs(e.key), lines.join(QStringLiteral("<br>")));
        } else {
            h.row(qs(e.key), esc(flow(e.value)));
        }
    }

    // The variables it reads or writes, at the shown tick (bold: changed by that tick).
    const QStringList vars = FindBar::variablesOf(node);
    if (!vars.isEmpty() && session_->build()) {
        const Program& prog = session_->build()->program;
        const std::vector<double>& mem = session_->shownMemory();
        const std::vector<std::string>& texts = session_->shownTexts();
        std::vector<int> changed;
        for (const auto& c : session_->shownChanges()) changed.push_back(c.first);
        for (const auto& c : session_->shownTextChanges()) changed.push_back(c.first);
        QStringList parts;
        for (const QString& v : vars) {
            const int slot = prog.slot(v.toStdString());
            QString item = esc(v) + QStringLiteral(" = ");
            if (slot < 0 || slot >= static_cast<int>(mem.size())) {
                item += QStringLiteral("?");
            } else {
                // A JavaScript variable's value text, cut short: an object can be big.
                const QString value =
                    session_->isTextSlot(slot) && slot < static_cast<int>(texts.size())
                        ? valuetext::shortened(qs(texts[static_cast<std::size_t>(slot)]), 80)
                        : qs(formatNumber(mem[static_cast<std::size_t>(slot)]));
                item += std::find(changed.begin(), changed.end(), slot) != changed.end()
                            ? QStringLiteral("<b>%1</b>").arg(esc(value))
                            : esc(value);
            }
            parts << item;
        }
        h.row(tr("Variables"), parts.join(QStringLiteral(", ")));
    }

    // The templated node(s) whose `$name` node this is, outermost first.
    for (int inst : rooted) {
        const TemplateInstance& in = tree.instances[static_cast<std::size_t>(inst)];
        h.heading(tr("Templated node %1").arg(esc(in.name)));
        h.row(tr("Template"), esc(in.templateName));
        QStringList args;
        for (const auto& e : in.args.entries()) args << esc(qs(e.key) + QStringLiteral(": ") + flow(e.value));
        h.row(tr("Arguments"), args.isEmpty() ? esc(tr("none")) : args.join(QStringLiteral("<br>")));
        h.row(tr("Members"), tr("%1 nodes").arg(in.members.size()) + QStringLiteral(" (") +
                                 esc(nodeList(tree, in.members, 8)) + QStringLiteral(")"));
        h.row(tr("View children"),
              in.viewChildren.empty() ? esc(tr("none")) : esc(nodeList(tree, in.viewChildren)));
        h.row(tr("Shown"), session_->isInstanceExpanded(inst) ? esc(tr("expanded (its members are drawn)"))
                                                              : esc(tr("hidden (drawn as one node)")));
        if (const QString p = place(in.loc); !p.isEmpty()) h.row(tr("Written at"), esc(p));
    }

    // Where it came from: the file, or the templated node whose template wrote it.
    h.heading(tr("Origin"));
    int gen = node.instance;
    if (!rooted.empty()) gen = tree.instances[static_cast<std::size_t>(rooted.front())].parentInstance;
    if (gen < 0) {
        h.row(tr("From"), esc(tr("the file")));
    } else {
        const TemplateInstance& g = tree.instances[static_cast<std::size_t>(gen)];
        h.row(tr("From template"),
              esc(tr("%1 (a member of the templated node %2)").arg(qs(g.templateName), qs(g.name))));
        QStringList chain;
        for (int p = g.parentInstance; p >= 0; p = tree.instances[static_cast<std::size_t>(p)].parentInstance)
            chain << qs(tree.instances[static_cast<std::size_t>(p)].name);
        if (!chain.isEmpty()) h.row(tr("Inside"), esc(chain.join(QStringLiteral(" \u2190 "))));
    }
    if (const QString p = place(node.loc); !p.isEmpty()) h.row(tr("Written at"), esc(p));
    if (session_->isCollapsed(n)) h.row(tr("Collapsed"), esc(tr("nothing below it is drawn")));

    html_ = h.finish();
    // Stepping must not jump the view; another node starts at the top.
    const int scroll = n == shownNode_ ? browser_->verticalScrollBar()->value() : 0;
    shownNode_ = n;
    browser_->setHtml(html_);
    browser_->verticalScrollBar()->setValue(scroll);
}

} // namespace tp::ui
