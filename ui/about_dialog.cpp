#include "about_dialog.h"

#include "app_icon.h"
#include "data_dirs.h"

#include "version_info.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

namespace tp::ui {

QString libraryVersions() {
    return QStringLiteral("Qt %1, %2")
        .arg(QString::fromLatin1(qVersion()), QString::fromStdString(engineLibraryVersions()));
}

QString versionReport() {
    const QString data = dataDir();
    return QStringLiteral("treeplate %1\n%2\nExamples and templates: %3\n")
        .arg(QString::fromLatin1(treeplateVersion()), libraryVersions(),
             data.isEmpty() ? QStringLiteral("not found") : data);
}

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("aboutDialog");
    setWindowTitle(tr("About Treeplate"));
    auto* icon = new QLabel(this);
    icon->setPixmap(appIcon().pixmap(96, 96));
    icon->setAlignment(Qt::AlignTop);
    const QString data = dataDir();
    auto* text = new QLabel(this);
    text->setObjectName("aboutText");
    text->setTextFormat(Qt::RichText);
    text->setWordWrap(true);
    text->setTextInteractionFlags(Qt::TextBrowserInteraction);
    text->setOpenExternalLinks(true);
    text->setText(
        tr("<h2>Treeplate %1</h2>"
           "<p>Editor and step-by-step debugger for behavior trees with memory and node templates: "
           "design a tree, write reusable templates, step it tick by tick and watch every node's state "
           "and every variable. Files written for ABTM-1 and ABTM-2 load as they are.</p>"
           "<p>Built with %2.</p>"
           "<p>After E. Safronov's <i>Node Templates to improve Reusability and Modularity of Behavior "
           "Trees</i> and his ABTM libraries. Qt is under the LGPL 3, yaml-cpp and Duktape under the MIT "
           "licence, Graphviz under the Eclipse Public License.</p>"
           "<p>Examples and templates: %3</p>")
            .arg(QString::fromLatin1(treeplateVersion()), libraryVersions().toHtmlEscaped(),
                 data.isEmpty() ? tr("not found") : data.toHtmlEscaped()));
    text->setMinimumWidth(420);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    QPushButton* aboutQt = buttons->addButton(tr("About &Qt"), QDialogButtonBox::HelpRole);
    aboutQt->setObjectName("aboutQtButton");
    connect(aboutQt, &QPushButton::clicked, this, [this] { QMessageBox::aboutQt(this); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* row = new QHBoxLayout;
    row->addWidget(icon);
    row->addWidget(text, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(row);
    layout->addWidget(buttons);
}

} // namespace tp::ui
