#include "memory_menu.h"

#include "document_session.h"

#include "build.h"

#include <QActionGroup>
#include <QMessageBox>

namespace tp::ui {

namespace {

// "" (automatic), "numeric" or "javascript": the key as the document writes it.
void setMemoryKey(DocumentSession* session, QWidget* parent, const QString& key, const QString& name) {
    QString why;
    const std::string k = key.toStdString();
    const bool ok = session->edit(
        name,
        [&](Document& doc, std::string& error) {
            const std::string now = doc.memory.isScalar() ? doc.memory.text() : std::string();
            if (now == k) {
                error = "the document already says so";
                return false;
            }
            if (k.empty()) {
                doc.memory = Value();
                std::erase(doc.sectionOrder, "memory");
            } else {
                doc.memory = Value::scalar(k, doc.memory.loc);
                if (std::find(doc.sectionOrder.begin(), doc.sectionOrder.end(), "memory") ==
                    doc.sectionOrder.end())
                    doc.sectionOrder.insert(doc.sectionOrder.begin(), "memory");
            }
            return true;
        },
        &why);
    if (!ok && !why.isEmpty() && why != QLatin1String("the document already says so"))
        QMessageBox::information(parent, QObject::tr("Memory"), why);
}

} // namespace

QMenu* makeMemoryMenu(DocumentSession* session, QWidget* parent) {
    auto* menu = new QMenu(QObject::tr("&Memory"), parent);
    auto* group = new QActionGroup(menu);
    struct Choice {
        QString label, key, command;
    };
    const Choice choices[] = {
        {QObject::tr("&Automatic (as the file says)"), QString(),
         QObject::tr("Choose the memory automatically")},
        {QObject::tr("&Numeric"), QStringLiteral("numeric"), QObject::tr("Run on numeric memory")},
        {QObject::tr("&JavaScript"), QStringLiteral("javascript"), QObject::tr("Run on JavaScript memory")},
    };
    for (const Choice& c : choices) {
        QAction* a = menu->addAction(c.label);
        a->setCheckable(true);
        a->setData(c.key);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, parent,
                         [=] { setMemoryKey(session, parent, c.key, c.command); });
    }
    menu->addSeparator();
    QAction* why = menu->addAction(QString());
    why->setEnabled(false);
    // The checks and the reason follow the document each time the menu opens.
    QObject::connect(menu, &QMenu::aboutToShow, menu, [=] {
        const Document* doc = session->document();
        // The key as the file spells it (`js`, `JavaScript`): checked by the kind it names.
        std::optional<MemoryKind> kind;
        if (doc && doc->memory.isScalar()) kind = parseMemoryKind(doc->memory.text());
        const QString key = !kind                             ? QString()
                            : *kind == MemoryKind::JavaScript ? QStringLiteral("javascript")
                                                              : QStringLiteral("numeric");
        for (QAction* a : group->actions()) a->setChecked(a->data().toString() == key);
        const Build* b = session->build();
        why->setText(b ? QString::fromStdString(describeMemory(b->memory)) : QObject::tr("No document"));
    });
    return menu;
}

} // namespace tp::ui
