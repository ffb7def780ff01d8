#include "example_files.h"

#include "data_dirs.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>

namespace tp::ui {
namespace {

// The paper's two first, then a tree with templates and samples, the JavaScript memory, import, errors.
const QStringList kTeachingOrder{"latch.yaml",  "sequence_star.yaml",  "robot_fetch.yaml", "delivery_js.yaml",
                                 "patrol.yaml", "skills_library.yaml", "errors.yaml"};

int rank(const QString& fileName) {
    const auto i = kTeachingOrder.indexOf(fileName);
    return i < 0 ? int(kTeachingOrder.size()) : int(i);
}

} // namespace

QString exampleDir() {
    const QString dir = examplesDir(); // installed beside the program, else the source tree's
    return dir.isEmpty() ? QString() : QDir(dir).canonicalPath();
}

QString exampleTitle(const QString& path) {
    QFile f(path);
    if (f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        const QString first = QString::fromUtf8(f.readLine()).trimmed();
        if (first.startsWith(QLatin1Char('#'))) {
            const QString title = first.mid(1).trimmed();
            if (!title.isEmpty()) return title;
        }
    }
    return QFileInfo(path).completeBaseName();
}

QList<ExampleFile> exampleFiles(const QString& dir) {
    if (dir.isEmpty()) return {};
    QStringList names = QDir(dir).entryList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name);
    names.erase(std::remove_if(names.begin(), names.end(),
                               [](const QString& n) { return n.endsWith(QLatin1String("_input.yaml")); }),
                names.end());
    std::stable_sort(names.begin(), names.end(),
                     [](const QString& a, const QString& b) { return rank(a) < rank(b); });
    QList<ExampleFile> out;
    for (const QString& n : names) {
        const QString path = QDir(dir).absoluteFilePath(n);
        out.push_back({path, exampleTitle(path)});
    }
    return out;
}

} // namespace tp::ui
