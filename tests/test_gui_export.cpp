// Canvas export and autosave: the SVG paint device on its own (every primitive it writes, parsed back), the
// latch canvas exported as SVG and PNG after a few ticks (well-formed, the node names as text, the state
// colours on borders and edges, the fills in the pixels), refused exports (extension, size, unwritable
// place) that leave existing files alone, and the autosave store's round trip.
#include "autosave_store.h"
#include "canvas_export.h"
#include "colors.h"
#include "document_session.h"
#include "gui_test_util.h"
#include "node_item.h"
#include "svg_paint_device.h"
#include "tree_scene.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>
#include <memory>
#include <unistd.h>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

struct SvgElement {
    QString name;
    QXmlStreamAttributes attributes;
    QString text; // <text> only
    QString attr(const char* a) const { return attributes.value(QLatin1String(a)).toString(); }
    double number(const char* a) const { return attr(a).toDouble(); }
};

struct SvgDocument {
    QString error; // "" when well-formed
    QString viewBox, title;
    double width = 0, height = 0;
    std::vector<SvgElement> elements; // below the root, in document order

    std::vector<SvgElement> all(const char* name) const {
        std::vector<SvgElement> out;
        for (const SvgElement& e : elements)
            if (e.name == QLatin1String(name)) out.push_back(e);
        return out;
    }
    // The shapes (paths and rects) whose `attribute` is `color`.
    int countShapes(const char* attribute, const QColor& color) const {
        int n = 0;
        for (const SvgElement& e : elements)
            if ((e.name == QLatin1String("path") || e.name == QLatin1String("rect")) &&
                e.attr(attribute) == color.name())
                ++n;
        return n;
    }
};

SvgDocument parseSvg(const QByteArray& data) {
    SvgDocument doc;
    QXmlStreamReader r(data);
    bool root = true;
    while (!r.atEnd()) {
        if (r.readNext() != QXmlStreamReader::StartElement) continue;
        if (root) {
            root = false;
            if (r.name() != QLatin1String("svg") ||
                r.namespaceUri() != QLatin1String("http://www.w3.org/2000/svg"))
                doc.error = QStringLiteral("the root is not <svg>");
            doc.viewBox = r.attributes().value(QLatin1String("viewBox")).toString();
            doc.width = r.attributes().value(QLatin1String("width")).toDouble();
            doc.height = r.attributes().value(QLatin1String("height")).toDouble();
            continue;
        }
        if (r.name() == QLatin1String("title")) {
            doc.title = r.readElementText();
            continue;
        }
        SvgElement e{r.name().toString(), r.attributes(), {}};
        if (e.name == QLatin1String("text")) e.text = r.readElementText();
        doc.elements.push_back(e);
    }
    if (r.hasError()) doc.error = r.errorString();
    return doc;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeFile(const QString& path, const QByteArray& data) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(data) == data.size();
}

bool setModified(const QString& path, const QDateTime& time) {
    QFile f(path);
    return f.open(QIODevice::ReadWrite) && f.setFileTime(time, QFileDevice::FileModificationTime);
}

void keepArtifact(const QString& path, const QString& name) {
    const QString to = artifactsDir() + QLatin1Char('/') + name;
    QFile::remove(to);
    QFile::copy(path, to);
}

int countPixels(const QImage& image, const QColor& color) {
    int n = 0;
    const QRgb want = color.rgb();
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += image.pixel(x, y) == want;
    return n;
}

// The size exportSceneImage gives a scene at scale 1.
QSize exportSize(const QGraphicsScene& scene) {
    const QRectF r = scene.itemsBoundingRect();
    return {int(std::ceil(r.width() + 2 * kExportMargin)), int(std::ceil(r.height() + 2 * kExportMargin))};
}

} // namespace

class TestGuiExport : public QObject {
    Q_OBJECT

    std::unique_ptr<DocumentSession> session;
    std::unique_ptr<TreeScene> scene;

    int node(const char* name) const { return session->tree().find(name); }
    NodeItem* item(const char* name) const { return scene->itemForNode(node(name)); }

    // The latch expanded (a frame, three nodes, two edges), three ticks in: `example` and `c` succeeded,
    // the mask still running (SPEC §8).
    void openLatch() {
        session = std::make_unique<DocumentSession>();
        scene = std::make_unique<TreeScene>(session.get());
        QVERIFY(session->open(example("latch.yaml")));
        session->setInstanceExpanded(session->tree().instanceByName.at("example"), true);
        for (int t = 0; t < 3; ++t) session->step();
        QCOMPARE(item("example")->state(), State::Success);
        QCOMPARE(item("c")->state(), State::Success);
        QCOMPARE(item("_example_mask")->state(), State::Running);
    }

  private slots:
    void cleanup() {
        scene.reset();
        session.reset();
    }

    // Each primitive the engine writes, read back from the XML.
    void svgDevicePrimitives() {
        SvgPaintDevice device(QSize(200, 100), 96);
        device.setTitle(QStringLiteral("a & b"));
        QCOMPARE(device.width(), 200);
        QCOMPARE(device.logicalDpiY(), 96);
        QPainter p(&device);
        QVERIFY(p.isActive());
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(QPen(QColor(10, 20, 30, 51), 2, Qt::DashLine, Qt::RoundCap, Qt::MiterJoin));
        p.setBrush(QColor(200, 0, 0));
        p.drawRect(QRectF(1, 2, 30, 40));
        p.setPen(Qt::NoPen);
        p.setOpacity(0.5);
        p.drawEllipse(QRectF(50, 10, 20, 10));
        p.setOpacity(1);
        QPainterPath closed;
        closed.addRoundedRect(QRectF(100, 10, 40, 20), 5, 5);
        p.setPen(QPen(Qt::green, 3));
        p.drawPath(closed);
        p.save();
        p.translate(10, 5);
        p.rotate(90);
        p.drawLine(QPointF(0, 0), QPointF(10, 0));
        p.scale(2, 2);
        p.setPen(QPen(Qt::blue, 0)); // cosmetic: one pixel whatever the scale
        const QPointF pts[] = {{0, 0}, {5, 5}, {10, 0}};
        p.drawPolyline(pts, 3);
        p.restore();
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(12);
        font.setBold(true);
        p.setFont(font);
        p.setPen(Qt::black);
        p.drawText(QPointF(5, 90), QStringLiteral("a < b & \"c\"  d"));
        QImage red(4, 4, QImage::Format_ARGB32);
        red.fill(Qt::red);
        p.drawImage(QRectF(150, 50, 8, 8), red);
        p.end();

        const QByteArray data = device.data();
        {
            QFile f(artifactsDir() + QStringLiteral("/export_primitives.svg"));
            if (f.open(QIODevice::WriteOnly)) f.write(data);
        }
        const SvgDocument svg = parseSvg(data);
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        QCOMPARE(svg.viewBox, QStringLiteral("0 0 200 100"));
        QCOMPARE(svg.width, 200.0);
        QCOMPARE(svg.title, QStringLiteral("a & b"));

        const auto rects = svg.all("rect");
        QCOMPARE(rects.size(), std::size_t(1));
        const SvgElement& r = rects[0];
        QCOMPARE(r.number("x"), 1.0);
        QCOMPARE(r.number("height"), 40.0);
        QCOMPARE(r.attr("fill"), QStringLiteral("#c80000"));
        QCOMPARE(r.attr("stroke"), QStringLiteral("#0a141e"));
        QCOMPARE(r.number("stroke-opacity"), 0.2);
        QCOMPARE(r.number("stroke-width"), 2.0);
        QCOMPARE(r.attr("stroke-dasharray"), QStringLiteral("8 4")); // Qt's 4, 2 in pen widths
        QCOMPARE(r.attr("stroke-linecap"), QStringLiteral("round"));
        QCOMPARE(r.number("stroke-miterlimit"), 4.0);
        QVERIFY(r.attr("transform").isEmpty());
        QVERIFY(r.attr("shape-rendering").isEmpty()); // antialiased

        const auto ellipses = svg.all("ellipse");
        QCOMPARE(ellipses.size(), std::size_t(1));
        QCOMPARE(ellipses[0].number("cx"), 60.0);
        QCOMPARE(ellipses[0].number("ry"), 5.0);
        QCOMPARE(ellipses[0].number("fill-opacity"), 0.5);
        QCOMPARE(ellipses[0].attr("stroke"), QStringLiteral("none"));

        const auto paths = svg.all("path");
        QCOMPARE(paths.size(), std::size_t(1));
        QVERIFY(paths[0].attr("d").startsWith(QLatin1Char('M')));
        QVERIFY(paths[0].attr("d").contains(QLatin1Char('C')));
        QVERIFY(paths[0].attr("d").endsWith(QLatin1Char('Z'))); // joined where it closes, not capped
        QCOMPARE(paths[0].attr("stroke"), QStringLiteral("#00ff00"));
        QCOMPARE(paths[0].attr("stroke-linejoin"), QStringLiteral("bevel")); // Qt's default

        const auto lines = svg.all("line");
        QCOMPARE(lines.size(), std::size_t(1));
        QCOMPARE(lines[0].attr("transform"), QStringLiteral("matrix(0 1 -1 0 10 5)"));
        QCOMPARE(lines[0].attr("fill"), QStringLiteral("none"));
        QCOMPARE(lines[0].number("x2"), 10.0);

        const auto polylines = svg.all("polyline");
        QCOMPARE(polylines.size(), std::size_t(1));
        QCOMPARE(polylines[0].attr("points"), QStringLiteral("0,0 5,5 10,0"));
        QCOMPARE(polylines[0].attr("transform"), QStringLiteral("matrix(0 2 -2 0 10 5)"));
        QCOMPARE(polylines[0].number("stroke-width"), 0.5); // one pixel at scale 2
        QCOMPARE(polylines[0].attr("fill"), QStringLiteral("none"));

        const auto texts = svg.all("text");
        QCOMPARE(texts.size(), std::size_t(1));
        const SvgElement& t = texts[0];
        QCOMPARE(t.text, QStringLiteral("a < b & \"c\"  d"));
        QCOMPARE(t.number("x"), 5.0);
        QCOMPARE(t.number("y"), 90.0); // the baseline
        QCOMPARE(t.number("font-size"), 12.0);
        QCOMPARE(t.attr("font-weight"), QStringLiteral("700"));
        QVERIFY(t.attr("font-family").contains(QStringLiteral("DejaVu Sans")));
        QCOMPARE(t.attr("fill"), QStringLiteral("#000000"));
        QCOMPARE(
            t.attributes.value(QLatin1String("http://www.w3.org/XML/1998/namespace"), QLatin1String("space")),
            QLatin1String("preserve"));

        const auto images = svg.all("image");
        QCOMPARE(images.size(), std::size_t(1));
        QCOMPARE(images[0].number("width"), 8.0);
        const QString href =
            images[0]
                .attributes.value(QLatin1String("http://www.w3.org/1999/xlink"), QLatin1String("href"))
                .toString();
        QVERIFY(href.startsWith(QStringLiteral("data:image/png;base64,")));
        const QImage decoded = QImage::fromData(QByteArray::fromBase64(href.mid(22).toLatin1()), "PNG");
        QCOMPARE(decoded.size(), QSize(4, 4));
        QCOMPARE(decoded.pixelColor(2, 2), QColor(Qt::red));

        // A new painter starts a new document.
        QPainter again(&device);
        again.end();
        const SvgDocument empty = parseSvg(device.data());
        QVERIFY(empty.error.isEmpty() && empty.elements.empty() && empty.title == QStringLiteral("a & b"));
    }

    void svgOfLatch() {
        openLatch();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("latch.svg"));
        QString error;
        QVERIFY2(exportSceneImage(*scene, path, &error), qPrintable(error));
        const QByteArray data = readAll(path);
        keepArtifact(path, QStringLiteral("export_latch.svg"));
        const SvgDocument svg = parseSvg(data);
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        const QSize size = exportSize(*scene);
        QCOMPARE(svg.viewBox, QStringLiteral("0 0 %1 %2").arg(size.width()).arg(size.height()));
        QCOMPARE(svg.width, double(size.width()));
        QCOMPARE(svg.height, double(size.height()));
        QCOMPARE(svg.title, QStringLiteral("latch"));
        // The white background first, covering everything.
        QVERIFY(!svg.elements.empty());
        QCOMPARE(svg.elements.front().name, QStringLiteral("rect"));
        QCOMPARE(svg.elements.front().attr("fill"), QStringLiteral("#ffffff"));
        QCOMPARE(svg.elements.front().number("width"), double(size.width()));

        // The node names as text: the expanded `example`, the mask, `c` and the frame's label.
        QStringList texts;
        for (const SvgElement& t : svg.all("text")) texts << t.text;
        const QString all = texts.join(QLatin1Char('|'));
        QVERIFY2(all.contains(QStringLiteral("example")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("_example_mask")), qPrintable(all));
        QVERIFY2(texts.contains(QStringLiteral("c")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("latch")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("x = 1")), qPrintable(all));
        for (const SvgElement& t : svg.all("text")) {
            QVERIFY(t.number("font-size") > 4);
            QVERIFY(!t.attr("font-family").isEmpty());
        }

        // Borders in the state colours (two succeeded, one running), edges likewise, fills by kind.
        const QColor success = colors::state(State::Success), running = colors::state(State::Running);
        QVERIFY(svg.countShapes("stroke", success) >= 3); // example, c, the edge to c
        QVERIFY(svg.countShapes("stroke", running) >= 2); // the mask and the edge to it
        QVERIFY(svg.countShapes("fill", colors::conditionFill()) >= 1);
        QVERIFY(svg.countShapes("fill", colors::viewChildFill()) >= 1);
        QVERIFY(svg.countShapes("fill", colors::controlFill()) >= 2); // the background and `example`
        // The frame: translucent purple.
        bool frame = false;
        for (const SvgElement& e : svg.all("path"))
            frame |= e.attr("fill") == colors::templateAccent().name() &&
                     std::abs(e.number("fill-opacity") - colors::frameFill().alphaF()) < 0.002;
        QVERIFY(frame);
        // Nodes carry their position as a transform; edges are in scene coordinates shifted into the image.
        bool transformed = false;
        for (const SvgElement& e : svg.all("path"))
            transformed |= e.attr("transform").startsWith(QLatin1String("matrix("));
        QVERIFY(transformed);

        // After a tick back the colours follow (the export draws what the scene shows).
        session->stepBack();
        QVERIFY(exportSceneImage(*scene, path, &error));
        const SvgDocument before = parseSvg(readAll(path));
        QVERIFY(before.error.isEmpty());
        QCOMPARE(before.countShapes("stroke", success), 0);
    }

    // Tick 4: `c` was not ticked (dimmed: translucent, dashed border); then collapsed (counts with dots).
    void svgDimmedAndCollapsed() {
        openLatch();
        session->step();
        QVERIFY(item("c")->isDimmed());
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("dimmed.svg"));
        QString error;
        QVERIFY2(exportSceneImage(*scene, path, &error), qPrintable(error));
        keepArtifact(path, QStringLiteral("export_latch_dimmed.svg"));
        SvgDocument svg = parseSvg(readAll(path));
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        const QString success = colors::state(State::Success).name();
        bool dashedBorder = false, dimmedEdge = false, dimmedText = false;
        for (const SvgElement& e : svg.all("path")) {
            if (e.attr("stroke") != success) continue;
            dashedBorder |= e.attr("stroke-dasharray") == QStringLiteral("6 4.5") && // {2, 1.5} x 3 px
                            e.number("stroke-opacity") == colors::kDimmedOpacity &&
                            e.attr("fill") == colors::viewChildFill().name() &&
                            e.number("fill-opacity") == colors::kDimmedOpacity;
            dimmedEdge |= e.attr("fill") == QStringLiteral("none") && e.attr("stroke-dasharray").isEmpty() &&
                          e.number("stroke-opacity") == colors::kDimmedOpacity;
        }
        for (const SvgElement& t : svg.all("text"))
            dimmedText |= t.text == QStringLiteral("c") && t.number("fill-opacity") == 0.7;
        QVERIFY(dashedBorder);
        QVERIFY(dimmedEdge);
        QVERIFY(dimmedText);

        session->setCollapsed(node("example"), true);
        QVERIFY(exportSceneImage(*scene, path, &error));
        keepArtifact(path, QStringLiteral("export_latch_collapsed.svg"));
        svg = parseSvg(readAll(path));
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        const auto dots = svg.all("ellipse");
        QVERIFY(!dots.empty());
        for (const SvgElement& d : dots) {
            QVERIFY(d.attr("fill") == colors::state(State::Running).name() || d.attr("fill") == success);
            QCOMPARE(d.attr("stroke"), QStringLiteral("none"));
            QCOMPARE(d.number("rx"), 4.0);
        }
        QStringList texts;
        for (const SvgElement& t : svg.all("text")) texts << t.text;
        QVERIFY2(texts.contains(QStringLiteral("+2")), qPrintable(texts.join(QLatin1Char('|'))));
    }

    void pngOfLatch() {
        openLatch();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("latch.PNG")); // the extension in any case
        QString error;
        QVERIFY2(exportSceneImage(*scene, path, &error), qPrintable(error));
        keepArtifact(path, QStringLiteral("export_latch.png"));
        QImage image(path, "PNG");
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), exportSize(*scene) * kPngScale);
        QCOMPARE(image.pixelColor(0, 0), QColor(Qt::white));
        QVERIFY(countPixels(image, colors::conditionFill()) > 500); // the mask's box, at 2x
        QVERIFY(countPixels(image, colors::viewChildFill()) > 500); // c
        // The success border somewhere (antialiased edges aside, the 3 px border is 6 px here).
        QVERIFY(countPixels(image, colors::state(State::Success)) > 100);
        // A given rect, at the same scale.
        QVERIFY(exportSceneImage(*scene, path, &error, QRectF(0, 0, 100, 50)));
        QCOMPARE(QImage(path).size(), QSize(200, 100));
    }

    // 400 expanded latches (1,201 nodes, 400 frames): SVG in well under a second; far too wide for PNG.
    void largeTree() {
        session = std::make_unique<DocumentSession>();
        scene = std::make_unique<TreeScene>(session.get());
        scene->setWideNodes({WideNodes::Mode::Strip}); // 400 children side by side
        QVERIFY(session->loadText(latchesYaml(400)));
        session->expandAll();
        session->step();
        QCOMPARE(scene->nodeItems().size(), std::size_t(1201));
        QTemporaryDir dir;
        QString error;
        QElapsedTimer timer;
        timer.start();
        QVERIFY2(exportSceneImage(*scene, dir.filePath(QStringLiteral("large.svg")), &error),
                 qPrintable(error));
        const qint64 ms = timer.elapsed();
        const QByteArray data = readAll(dir.filePath(QStringLiteral("large.svg")));
        qInfo("SVG of 1,201 nodes: %lld ms, %lld KB", ms, static_cast<long long>(data.size() / 1024));
        QVERIFY(ms < 3000);
        const SvgDocument svg = parseSvg(data);
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        QVERIFY(svg.all("text").size() >= 1201);
        QVERIFY(!exportSceneImage(*scene, dir.filePath(QStringLiteral("large.png")), &error));
        QVERIFY2(error.contains(QStringLiteral("SVG")), qPrintable(error));
    }

    void refusesUnknownExtensions() {
        openLatch();
        QTemporaryDir dir;
        QString error;
        QVERIFY(!exportSceneImage(*scene, dir.filePath(QStringLiteral("latch.jpg")), &error));
        QVERIFY2(error.contains(QStringLiteral(".jpg")), qPrintable(error));
        QVERIFY(!exportSceneImage(*scene, dir.filePath(QStringLiteral("latch")), &error));
        QVERIFY2(error.contains(QStringLiteral("no extension")), qPrintable(error));
        QVERIFY(!exportSceneImage(*scene, dir.filePath(QStringLiteral("latch.svg.bak")), nullptr));
        QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
        QGraphicsScene empty;
        QVERIFY(!exportSceneImage(empty, dir.filePath(QStringLiteral("empty.svg")), &error));
        QVERIFY2(error.contains(QStringLiteral("empty")), qPrintable(error));
    }

    // A folder that cannot exist (its parent is a regular file) fails for root too.
    void unwritablePlaceKeepsFiles() {
        openLatch();
        QTemporaryDir dir;
        const QString blocker = dir.filePath(QStringLiteral("notafolder"));
        QVERIFY(writeFile(blocker, "keep me"));
        for (const char* name : {"/latch.svg", "/latch.png"}) {
            QString error;
            QVERIFY(!exportSceneImage(*scene, blocker + QLatin1String(name), &error));
            QVERIFY2(error.startsWith(QStringLiteral("Cannot write")) && error.size() > 20 + blocker.size(),
                     qPrintable(error));
        }
        QCOMPARE(readAll(blocker), QByteArray("keep me"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"notafolder"});
        // Over an existing file, a successful export replaces it whole.
        const QString target = dir.filePath(QStringLiteral("latch.svg"));
        QVERIFY(writeFile(target, "old"));
        QVERIFY(exportSceneImage(*scene, target, nullptr));
        QVERIFY(readAll(target).startsWith("<?xml"));
    }

    void readOnlyFolderKeepsFile() {
        if (geteuid() == 0) QSKIP("root writes into read-only folders");
        openLatch();
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("latch.svg"));
        QVERIFY(writeFile(target, "old"));
        QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner));
        QString error;
        const bool ok = exportSceneImage(*scene, target, &error);
        QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        QVERIFY(!ok);
        QVERIFY2(error.contains(QStringLiteral("Cannot write")), qPrintable(error));
        QCOMPARE(readAll(target), QByteArray("old"));
    }

    void pngSizeLimits() {
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("big.png"));
        QVERIFY(writeFile(target, "old"));
        QString error;
        {
            // Too wide even at scale 1: refused, SVG suggested, the old file left.
            QGraphicsScene wide;
            wide.addRect(0, 0, 20000, 50);
            QVERIFY(!exportSceneImage(wide, target, &error));
            QVERIFY2(error.contains(QStringLiteral("SVG")) && error.contains(QStringLiteral("20041")),
                     qPrintable(error));
            QCOMPARE(readAll(target), QByteArray("old"));
            QVERIFY(exportSceneImage(wide, dir.filePath(QStringLiteral("big.svg")), &error));
        }
        {
            // Under the side limit but too many bytes.
            QGraphicsScene square;
            square.addRect(0, 0, 9000, 9000);
            QVERIFY(!exportSceneImage(square, target, &error));
            QVERIFY2(error.contains(QStringLiteral("MB")), qPrintable(error));
            QCOMPARE(readAll(target), QByteArray("old"));
        }
        {
            // Too wide at scale 2 only: drawn at scale 1.
            QGraphicsScene wide;
            wide.addRect(0, 0, 10000, 50, QPen(Qt::NoPen), QBrush(Qt::red));
            QVERIFY2(exportSceneImage(wide, target, &error), qPrintable(error));
            const QImage image(target);
            QCOMPARE(image.size(), QSize(10040, 90));
            QCOMPARE(image.pixelColor(5000, 45), QColor(Qt::red));
        }
    }

    void autosaveRoundTrip() {
        QTemporaryDir store, work;
        const QString original = work.filePath(QStringLiteral("tree.yaml"));
        QVERIFY(writeFile(original, "nodes: {}\n"));
        QVERIFY(setModified(original, QDateTime::currentDateTime().addSecs(-60)));
        const QString text = QStringLiteral("nodes:\n  a: {type: condition, S: x > 1}  # é\n");
        auto run1 = std::make_unique<AutosaveStore>(store.path());
        QString error;
        const QString copy = run1->save(original, text, &error);
        QVERIFY2(!copy.isEmpty(), qPrintable(error));
        QCOMPARE(copy, run1->copyPathFor(original));
        QCOMPARE(QFileInfo(copy).dir().absolutePath(), QDir(store.path()).absolutePath());
        QVERIFY2(QFileInfo(copy).fileName().contains(
                     QRegularExpression(QStringLiteral("^tree\\.yaml\\.[0-9a-f]{8}\\.autosave\\.yaml$"))),
                 qPrintable(copy));
        QVERIFY(readAll(copy).startsWith("# "));                // a YAML comment records where it came from
        QCOMPARE(readAll(original), QByteArray("nodes: {}\n")); // never touched
        // Saving again replaces the copy; its lock is held beside it.
        QVERIFY(!run1->save(original, text + QStringLiteral("# more\n")).isEmpty());
        QVERIFY(!run1->save(original, text).isEmpty());
        QCOMPARE(QDir(store.path()).entryList(QDir::Files),
                 QStringList({QFileInfo(copy).fileName(), QFileInfo(copy).fileName() + ".lock"}));
        // The copies this store wrote are its own work in progress, not left over; nor are they for
        // another instance running meanwhile, which writes its copy of the same file beside them.
        QVERIFY(run1->pending().isEmpty());
        {
            AutosaveStore meanwhile(store.path());
            QVERIFY(meanwhile.pending().isEmpty());
            const QString second = meanwhile.save(original, QStringLiteral("other"));
            QCOMPARE(second, QString(copy).replace(".autosave.yaml", "-2.autosave.yaml"));
            meanwhile.discard(original);
            QVERIFY(!QFile::exists(second));
        }
        QCOMPARE(readAll(copy).right(text.toUtf8().size()), text.toUtf8());

        // The next run finds it (the lock went with the store).
        run1.reset();
        QVERIFY(!QFile::exists(AutosaveStore::lockPathFor(copy)));
        AutosaveStore run2(store.path());
        const QList<AutosaveEntry> pending = run2.pending();
        QCOMPARE(pending.size(), qsizetype(1));
        QCOMPARE(pending[0].originalPath, QFileInfo(original).absoluteFilePath());
        QCOMPARE(pending[0].copyPath, copy);
        QCOMPARE(pending[0].text, text);
        QVERIFY(std::abs(pending[0].saved.secsTo(QDateTime::currentDateTime())) < 60);
        QCOMPARE(run2.restoreText(pending[0]), text);
        run2.discard(pending[0]);
        QVERIFY(!QFile::exists(copy));
        QVERIFY(run2.pending().isEmpty());
        QCOMPARE(run2.restoreText(pending[0]), QString());
        QCOMPARE(readAll(original), QByteArray("nodes: {}\n"));
    }

    void autosavePendingNewestFirstAndStale() {
        QTemporaryDir store, work;
        const QString a = work.filePath(QStringLiteral("a.yaml")),
                      b = work.filePath(QStringLiteral("b.yaml"));
        const QString other = work.filePath(QStringLiteral("sub/a.yaml")); // same name, other folder
        const QString stale = work.filePath(QStringLiteral("stale.yaml"));
        QVERIFY(writeFile(a, "a") && writeFile(stale, "saved since"));
        for (const QString& f : {a, stale})
            QVERIFY(setModified(f, QDateTime::currentDateTime().addSecs(-60)));
        {
            AutosaveStore run1(store.path());
            QVERIFY(!run1.save(a, QStringLiteral("A")).isEmpty());
            QTest::qWait(20);
            QVERIFY(!run1.save(stale, QStringLiteral("old work")).isEmpty());
            QTest::qWait(20);
            QVERIFY(!run1.save(QString(), QStringLiteral("untitled work")).isEmpty());
            QTest::qWait(20);
            QVERIFY(!run1.save(b, QStringLiteral("B")).isEmpty()); // b.yaml does not exist (yet): kept
            QTest::qWait(20);
            QVERIFY(!run1.save(other, QStringLiteral("other A")).isEmpty());
            QVERIFY(run1.copyPathFor(a) != run1.copyPathFor(other));
            QVERIFY(
                QFileInfo(run1.copyPathFor(QString())).fileName().startsWith(QStringLiteral("untitled.")));
        }
        QVERIFY(writeFile(QDir(store.path()).filePath(QStringLiteral("notes.autosave.yaml")), "not a copy"));
        // The original of `stale` is saved after its copy was written: the copy is out of date.
        QVERIFY(setModified(stale, QDateTime::currentDateTime().addSecs(3600)));
        const QString staleCopy = AutosaveStore(store.path()).copyPathFor(stale);
        QVERIFY(QFile::exists(staleCopy));

        AutosaveStore run2(store.path());
        const QList<AutosaveEntry> pending = run2.pending();
        QStringList texts;
        for (const AutosaveEntry& e : pending) texts << e.text;
        QCOMPARE(texts, QStringList({"other A", "B", "untitled work", "A"}));
        QVERIFY(!QFile::exists(staleCopy));           // deleted
        QCOMPARE(pending[2].originalPath, QString()); // untitled
        QCOMPARE(pending[1].originalPath, QFileInfo(b).absoluteFilePath());
        for (int i = 1; i < pending.size(); ++i) QVERIFY(pending[i - 1].saved >= pending[i].saved);
        QVERIFY(
            QFile::exists(QDir(store.path()).filePath(QStringLiteral("notes.autosave.yaml")))); // not ours
        // Declining an untitled copy of an earlier run removes it.
        run2.discard(pending[2]);
        QCOMPARE(run2.pending().size(), qsizetype(3));
        QCOMPARE(readAll(a), QByteArray("a"));
    }

    void autosaveFailure() {
        QTemporaryDir dir;
        const QString blocker = dir.filePath(QStringLiteral("file"));
        QVERIFY(writeFile(blocker, "x"));
        AutosaveStore store(blocker + QStringLiteral("/autosave"));
        QString error;
        QVERIFY(store.save(dir.filePath(QStringLiteral("t.yaml")), QStringLiteral("t"), &error).isEmpty());
        QVERIFY2(error.contains(QStringLiteral("autosave")), qPrintable(error));
        QVERIFY(store.pending().isEmpty());
        QVERIFY(AutosaveStore::defaultDirectory().endsWith(QStringLiteral("/autosave")));
    }
};

QTEST_MAIN(TestGuiExport)
#include "gui_test_util.h"
#include "test_gui_export.moc"
