#include "template_tab.h"

#include "document_session.h"
#include "edit_actions.h"
#include "inspector_panel.h"
#include "template_preview.h"
#include "tree_canvas.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace tp::ui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

TemplateTab::TemplateTab(DocumentSession* mainSession, const QString& templateName, QWidget* parent)
    : QWidget(parent), main_(mainSession), preview_(new DocumentSession(this)), name_(templateName) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* header = new QHBoxLayout;
    header->setContentsMargins(8, 4, 8, 4);
    note_ = new QLabel(this);
    note_->setObjectName(QStringLiteral("templateNote"));
    note_->setWordWrap(true);
    copy_ = new QPushButton(tr("Copy into This Document"), this);
    copy_->setObjectName(QStringLiteral("copyIntoDocument"));
    header->addWidget(note_, 1);
    header->addWidget(copy_);
    layout->addLayout(header);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("templateStatus"));
    status_->setContentsMargins(8, 0, 8, 4);
    status_->setStyleSheet(QStringLiteral("color: #555"));
    status_->hide();
    layout->addWidget(status_);
    canvas_ = new TreeCanvas(preview_, this);
    canvas_->setLegendVisible(false); // states mean nothing here: the template never runs on its tab
    layout->addWidget(canvas_, 1);
    edit_ = new EditActions(main_, preview_, name_, canvas_);
    inspector_ = new InspectorPanel(preview_);
    inspector_->setTemplateScope(main_, [this] { return name_; });
    connect(inspector_, &InspectorPanel::message, this, &TemplateTab::showStatus);

    connect(copy_, &QPushButton::clicked, this, &TemplateTab::copyIntoDocument);
    connect(edit_, &EditActions::message, this, &TemplateTab::showStatus);
    edit_->attach(canvas_);
    connect(main_, &DocumentSession::documentChanged, this, &TemplateTab::refresh);
    refresh();
}

TemplateTab::~TemplateTab() {
    delete inspector_; // before the preview it shows
}

InspectorPanel* TemplateTab::inspector() const {
    return inspector_;
}

bool TemplateTab::isReadOnly() const {
    const Document* doc = main_->document();
    return !doc || !doc->findTemplate(name_.toStdString());
}

QString TemplateTab::title() const {
    const QString t = QLatin1Char('<') + name_ + QLatin1Char('>');
    if (!exists_ || !isReadOnly()) return t;
    const Build* b = main_->build();
    const std::string name = name_.toStdString();
    const TemplateDecl* d = b ? b->library.templates.find(name) : nullptr;
    return d && d->builtin ? tr("%1 (built-in)").arg(t) : tr("%1 (imported)").arg(t);
}

// A template that left the document under its old name and came back, same body, under a name that is new:
// renamed (by the actions, by typing, by undo or redo).
QString TemplateTab::followRename() const {
    if (edit_->templateScope() != name_) return edit_->templateScope(); // EditActions::renameTemplate
    const Document* doc = main_->document();
    if (!wasOwn_ || doc->findTemplate(name_.toStdString())) return {};
    for (const TemplateDecl& t : doc->templates)
        if (!lastOwnNames_.count(t.name) && t.body == lastBody_) return qs(t.name);
    return {};
}

void TemplateTab::refresh() {
    const Document* doc = main_->document();
    const Build* b = main_->build();
    if (!doc || !b) return; // nothing read: keep showing the last template
    if (const QString renamed = followRename(); !renamed.isEmpty()) {
        name_ = renamed;
        edit_->setTemplateScope(name_);
    }
    const std::string name = name_.toStdString();
    const TemplateDecl* own = doc->findTemplate(name);
    // Without its own, the document's instances use the import's or the built-in: show that one.
    const TemplateDecl* t = own ? own : b->library.templates.find(name);
    wasOwn_ = own != nullptr;
    lastBody_ = t ? t->body : Value();
    lastOwnNames_.clear();
    for (const TemplateDecl& d : doc->templates) lastOwnNames_.insert(d.name);

    const bool existed = exists_;
    exists_ = t != nullptr;
    if (t) {
        const TemplatePreview p = makeTemplatePreview(*t, *doc, b->library.templates);
        const QString yaml = qs(p.yaml);
        // A new preview only for another file; otherwise an edit of it, which keeps the view where it is.
        if (!preview_->hasDocument() || preview_->path() != main_->path())
            preview_->loadText(yaml, main_->path());
        else if (yaml != preview_->text())
            preview_->applyText(yaml);
        updateHeader(p.hasNameNode, p.hasUnpack);
    } else {
        note_->setText(tr("The document no longer has a template %1.").arg(name_));
        copy_->hide();
    }
    if (const QString t2 = title(); t2 != title_) {
        title_ = t2;
        emit titleChanged(title_);
    }
    if (existed && !exists_) emit templateRemoved();
}

void TemplateTab::updateHeader(bool hasNameNode, bool hasUnpack) {
    const std::string name = name_.toStdString();
    QString note;
    if (!isReadOnly()) {
        note = tr("Template <b>%1</b> of this document: every change applies to all its templated nodes. "
                  "Dashed boxes are its arguments.")
                   .arg(name_.toHtmlEscaped());
    } else {
        const Build* b = main_->build();
        const TemplateDecl* d = b->library.templates.find(name);
        note = d && d->builtin
                   ? tr("Built-in template <b>%1</b>, read-only: copy it into this document to change it.")
                         .arg(name_.toHtmlEscaped())
                   : tr("Template <b>%1</b> from %2, read-only: edit it there, or copy it into this "
                        "document.")
                         .arg(name_.toHtmlEscaped(), qs(b->library.templates.originOf(name)).toHtmlEscaped());
    }
    if (!hasNameNode) note += tr(" It has no <code>$name</code> node, the node its instances' parents tick.");
    if (hasUnpack)
        note += tr(" Nodes made by <code>unpack</code> (one per element of a list argument) are not drawn: "
                   "edit them in the YAML text.");
    note_->setText(note);
    copy_->setVisible(isReadOnly());
}

bool TemplateTab::copyIntoDocument() {
    const Document* doc = main_->document();
    const Build* b = main_->build();
    const std::string name = name_.toStdString();
    const TemplateDecl* t = doc && b && !doc->findTemplate(name) ? b->library.templates.find(name) : nullptr;
    if (!t) return false;
    TemplateDecl copy = *t;
    copy.builtin = false;
    copy.loc = {};
    const QString command = tr("Copy template %1 into the document").arg(name_);
    QString why;
    const bool ok = main_->edit(
        command,
        [&](Document& d, std::string&) {
            d.templates.push_back(copy);
            // A new `templates:` section goes above the nodes that use it.
            auto& order = d.sectionOrder;
            if (std::find(order.begin(), order.end(), "templates") == order.end())
                order.insert(std::find(order.begin(), order.end(), "nodes"), "templates");
            return true;
        },
        &why);
    showStatus(ok ? command : tr("%1: %2").arg(command, why));
    return ok;
}

void TemplateTab::showStatus(const QString& text) {
    status_->setText(text);
    status_->setVisible(!text.isEmpty());
}

void TemplateTab::renameTemplate() {
    edit_->renameTemplateDialog(name_);
}

} // namespace tp::ui
