// Canvas export and autosave: the latch canvas exported as SVG (through Qt Svg) and PNG after a few ticks
// (well-formed whatever the file's name, the node names as text in a font viewers know, the state colours
// on borders and edges, the SVG drawn back by Qt Svg's renderer and by librsvg matching the canvas where
// it is flat), refused exports (extension, size, unwritable place) that leave existing files alone, and
// the autosave store's round trip.
#include "autosave_store.h"
#include "canvas_export.h"
#include "colors.h"
#include "document_session.h"
#include "frame_item.h"
#include "gui_test_util.h"
#include "node_item.h"
#include "tree_scene.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFontInfo>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QHash>
#include <QImage>
#include <QMap>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QSvgRenderer>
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

// An element of the SVG with the presentation attributes it inherits from its groups (Qt Svg writes the
// painter's state on a <g> around the shapes drawn in it): what a viewer applies to it.
struct SvgElement {
    QString name;
    QXmlStreamAttributes attributes;  // its own
    QMap<QString, QString> inherited; // presentation attributes, its own over its ancestors'
    double opacity = 1;               // the product of the `opacity` of it and its groups
    bool transformed = false;         // it or a group has a transform other than the identity
    QString text;                     // <text> only
    QString attr(const char* a) const { return inherited.value(QLatin1String(a)); }
    double number(const char* a) const { return attr(a).toDouble(); }
    // The effective opacity of its fill (stroke): the colour's alpha times the groups' opacity.
    double fillOpacity() const {
        return (attr("fill-opacity").isEmpty() ? 1 : number("fill-opacity")) * opacity;
    }
    double strokeOpacity() const {
        return (attr("stroke-opacity").isEmpty() ? 1 : number("stroke-opacity")) * opacity;
    }
};

struct SvgDocument {
    QString error; // "" when well-formed
    QString viewBox, title, description, width, height;
    std::vector<SvgElement> elements; // below the root, in document order, groups left out

    std::vector<SvgElement> all(const char* name) const {
        std::vector<SvgElement> out;
        for (const SvgElement& e : elements)
            if (e.name == QLatin1String(name)) out.push_back(e);
        return out;
    }
    // The shapes whose `attribute` is `color`.
    int countShapes(const char* attribute, const QColor& color) const {
        int n = 0;
        for (const SvgElement& e : elements)
            if (e.name != QLatin1String("text") && e.attr(attribute) == color.name()) ++n;
        return n;
    }
};

bool isIdentity(const QString& transform) {
    static const QRegularExpression identity(
        QStringLiteral(R"(^\s*matrix\(\s*1[ ,]+0[ ,]+0[ ,]+1[ ,]+0[ ,]+0\s*\)\s*$)"));
    return transform.isEmpty() || identity.match(transform).hasMatch();
}

SvgDocument parseSvg(const QByteArray& data) {
    static const QStringList presentation{
        "fill",         "fill-opacity",     "fill-rule",         "stroke",         "stroke-opacity",
        "stroke-width", "stroke-dasharray", "stroke-dashoffset", "stroke-linecap", "stroke-linejoin",
        "font-family",  "font-size",        "font-weight",       "font-style",     "vector-effect"};
    struct Scope {
        QMap<QString, QString> inherited;
        double opacity = 1;
        bool transformed = false;
    };
    SvgDocument doc;
    QXmlStreamReader r(data);
    std::vector<Scope> scopes{Scope{}};
    bool root = true;
    while (!r.atEnd()) {
        const QXmlStreamReader::TokenType token = r.readNext();
        if (token == QXmlStreamReader::EndElement) {
            scopes.pop_back();
            continue;
        }
        if (token != QXmlStreamReader::StartElement) continue;
        if (root) {
            root = false;
            if (r.name() != QLatin1String("svg") ||
                r.namespaceUri() != QLatin1String("http://www.w3.org/2000/svg"))
                doc.error = QStringLiteral("the root is not <svg>");
            doc.viewBox = r.attributes().value(QLatin1String("viewBox")).toString();
            doc.width = r.attributes().value(QLatin1String("width")).toString();
            doc.height = r.attributes().value(QLatin1String("height")).toString();
            scopes.push_back(scopes.back());
            continue;
        }
        if (r.name() == QLatin1String("title") || r.name() == QLatin1String("desc")) {
            (r.name() == QLatin1String("title") ? doc.title : doc.description) = r.readElementText();
            continue; // readElementText consumed the end element
        }
        Scope scope = scopes.back();
        const QXmlStreamAttributes attributes = r.attributes();
        for (const QString& a : presentation)
            if (attributes.hasAttribute(a)) scope.inherited[a] = attributes.value(a).toString();
        if (attributes.hasAttribute(QLatin1String("opacity")))
            scope.opacity *= attributes.value(QLatin1String("opacity")).toDouble();
        scope.transformed |= !isIdentity(attributes.value(QLatin1String("transform")).toString());
        if (r.name() == QLatin1String("g")) {
            scopes.push_back(scope);
            continue;
        }
        SvgElement e{r.name().toString(), attributes, scope.inherited, scope.opacity, scope.transformed, {}};
        if (e.name == QLatin1String("text")) {
            e.text = r.readElementText(QXmlStreamReader::IncludeChildElements);
            doc.elements.push_back(e);
            continue;
        }
        doc.elements.push_back(e);
        scopes.push_back(scope);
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

// `source` of the scene as the canvas draws it, at scale 1, on white.
QImage canvasImage(QGraphicsScene& scene, const QRectF& source) {
    QImage canvas(source.size().toSize(), QImage::Format_RGB32);
    canvas.fill(Qt::white);
    QPainter p(&canvas);
    p.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    scene.render(&p, QRectF(canvas.rect()), source, Qt::IgnoreAspectRatio);
    return canvas;
}

// The share (in per cent) of the canvas's flat pixels (of one colour with the 5 x 5 around them) that
// `other` has in nearly the same colour.
int flatAgreement(const QImage& canvas, const QImage& other) {
    if (other.size() != canvas.size()) return 0;
    int n = 0, same = 0;
    for (int y = 2; y < canvas.height() - 2; ++y)
        for (int x = 2; x < canvas.width() - 2; ++x) {
            const QRgb c = canvas.pixel(x, y);
            bool flat = true;
            for (int dy = -2; dy <= 2 && flat; ++dy)
                for (int dx = -2; dx <= 2 && flat; ++dx) flat = canvas.pixel(x + dx, y + dy) == c;
            if (!flat) continue;
            ++n;
            const QRgb o = other.pixel(x, y);
            same += std::abs(qRed(o) - qRed(c)) <= 12 && std::abs(qGreen(o) - qGreen(c)) <= 12 &&
                    std::abs(qBlue(o) - qBlue(c)) <= 12;
        }
    return n ? same * 100 / n : 0;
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
        // The whole picture, one user unit a scene unit; width and height in mm at the screen's resolution
        // (96 dpi offscreen: as many CSS pixels as the viewBox has units).
        const QSize size = exportSize(*scene);
        QCOMPARE(svg.viewBox, QStringLiteral("0 0 %1 %2").arg(size.width()).arg(size.height()));
        QVERIFY2(svg.width.endsWith(QLatin1String("mm")), qPrintable(svg.width));
        QVERIFY(std::abs(svg.width.chopped(2).toDouble() / 25.4 * 96 - size.width()) < 0.01);
        QVERIFY(std::abs(svg.height.chopped(2).toDouble() / 25.4 * 96 - size.height()) < 0.01);
        QCOMPARE(svg.title, QStringLiteral("latch"));
        QVERIFY(!svg.description.isEmpty());
        // The white background first (after the empty <defs>), covering everything.
        const auto drawnFirst =
            std::find_if(svg.elements.begin(), svg.elements.end(),
                         [](const SvgElement& e) { return e.name != QLatin1String("defs"); });
        QVERIFY(drawnFirst != svg.elements.end());
        QCOMPARE(drawnFirst->name, QStringLiteral("rect"));
        QCOMPARE(drawnFirst->attr("fill"), QStringLiteral("#ffffff"));
        QCOMPARE(drawnFirst->attributes.value(QLatin1String("width")).toDouble(), double(size.width()));

        // The node names as text (searchable, selectable): the expanded `example`, the mask, `c`, the
        // frame's label and c's expression; in a font a viewer knows, with a generic fallback.
        QStringList texts;
        for (const SvgElement& t : svg.all("text")) texts << t.text;
        const QString all = texts.join(QLatin1Char('|'));
        QVERIFY2(all.contains(QStringLiteral("example")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("_example_mask")), qPrintable(all));
        QVERIFY2(texts.contains(QStringLiteral("c")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("latch")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("x = 1")), qPrintable(all));
        const QString measuredIn = QFontInfo(scene->font()).family();
        for (const SvgElement& t : svg.all("text")) {
            QVERIFY(t.number("font-size") > 4);
            const QString family = t.attr("font-family");
            QVERIFY2(family.startsWith(QLatin1Char('\'') + measuredIn + QLatin1Char('\'')) &&
                         family.endsWith(QLatin1String(", sans-serif")),
                     qPrintable(family));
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
                     std::abs(e.fillOpacity() - colors::frameFill().alphaF()) < 0.002;
        QVERIFY(frame);
        // Nodes carry their position as a transform.
        bool transformed = false;
        for (const SvgElement& e : svg.all("path")) transformed |= e.transformed;
        QVERIFY(transformed);

        // After a tick back the colours follow (the export draws what the scene shows).
        session->stepBack();
        QVERIFY(exportSceneImage(*scene, path, &error));
        const SvgDocument before = parseSvg(readAll(path));
        QVERIFY(before.error.isEmpty());
        QCOMPARE(before.countShapes("stroke", success), 0);
    }

    // What a viewer shows: the SVG drawn by Qt Svg's renderer has the canvas's colours where the canvas
    // has them: each node's fill, the frame's translucent tint, the borders, the white around.
    void svgLooksLikeTheCanvas() {
        openLatch();
        session->step(); // tick 4: `c` dimmed, its border dashed
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("latch.svg"));
        QString error;
        QVERIFY2(exportSceneImage(*scene, path, &error), qPrintable(error));
        const QSize size = exportSize(*scene);
        QRectF source = scene->itemsBoundingRect().adjusted(-kExportMargin, -kExportMargin, 0, 0);
        source.setSize(QSizeF(size));

        const QImage canvas = canvasImage(*scene, source);
        QSvgRenderer renderer(path);
        QVERIFY(renderer.isValid());
        QCOMPARE(renderer.viewBox(), QRect(QPoint(), size));
        QImage drawn(size, QImage::Format_RGB32);
        drawn.fill(Qt::black); // the SVG's own background must cover it
        {
            QPainter p(&drawn);
            p.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
            renderer.render(&p, QRectF(QPointF(), QSizeF(size)));
        }
        canvas.save(artifactsDir() + QStringLiteral("/export_latch_canvas.png"));
        drawn.save(artifactsDir() + QStringLiteral("/export_latch_svg_rendered.png"));

        auto close = [](QColor a, QColor b) {
            return std::abs(a.red() - b.red()) <= 12 && std::abs(a.green() - b.green()) <= 12 &&
                   std::abs(a.blue() - b.blue()) <= 12;
        };
        // Where the canvas is flat (a pixel and the 5 x 5 around it of one colour: fills, tints, the
        // background, thick borders; not the glyphs' and curves' antialiased edges, which move by a
        // fraction of a pixel), the SVG has the same colour.
        auto flat = [&](int x, int y) {
            const QRgb c = canvas.pixel(x, y);
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx)
                    if (!canvas.valid(x + dx, y + dy) || canvas.pixel(x + dx, y + dy) != c) return false;
            return true;
        };
        auto compare = [&](const QRect& r, QRgb only, int* n, int* same) {
            for (int y = r.top(); y <= r.bottom(); ++y)
                for (int x = r.left(); x <= r.right(); ++x)
                    if ((!only || canvas.pixel(x, y) == only) && flat(x, y)) {
                        ++*n;
                        *same += close(drawn.pixelColor(x, y), canvas.pixelColor(x, y));
                    }
        };
        // Each box's fill (its most frequent colour but white; for `c` dimmed, for the frame its
        // translucent tint) is there, and in the SVG too. Not all of it: the renderer lays text out a few
        // per cent narrower than the canvas did, so a glyph may fall between two of the canvas's words.
        auto compareBox = [&](const QRectF& sceneRect, const char* what) {
            const QRect r = sceneRect.translated(-source.topLeft()).toAlignedRect() & canvas.rect();
            QVERIFY2(!r.isEmpty(), what);
            QHash<QRgb, int> counts;
            for (int y = r.top(); y <= r.bottom(); ++y)
                for (int x = r.left(); x <= r.right(); ++x) ++counts[canvas.pixel(x, y)];
            QRgb fill = 0;
            for (auto it = counts.cbegin(); it != counts.cend(); ++it)
                if (it.key() != QColor(Qt::white).rgb() && (!fill || it.value() > counts[fill]))
                    fill = it.key();
            int n = 0, same = 0;
            compare(r, fill, &n, &same);
            QVERIFY2(n > 50 && same > n * 97 / 100, qPrintable(QStringLiteral("%1 (%2): %3 of %4 pixels")
                                                                   .arg(what, QColor(fill).name())
                                                                   .arg(same)
                                                                   .arg(n)));
        };
        for (const char* n : {"example", "_example_mask", "c"}) compareBox(item(n)->sceneBoundingRect(), n);
        QVERIFY(!scene->frameItems().empty());
        const QRectF frame = scene->frameItems().front()->sceneBoundingRect();
        compareBox(frame, "frame");
        // The tint is translucent: lighter than the accent colour, not white.
        const QPoint inFrame =
            (frame.topLeft() + QPointF(5, frame.height() / 2) - source.topLeft()).toPoint();
        QVERIFY2(close(drawn.pixelColor(inFrame), canvas.pixelColor(inFrame)),
                 qPrintable(drawn.pixelColor(inFrame).name() + canvas.pixelColor(inFrame).name()));
        QVERIFY(canvas.pixelColor(inFrame) != QColor(Qt::white));
        QVERIFY(canvas.pixelColor(inFrame) != colors::templateAccent());
        // The whole picture.
        int n = 0, same = 0;
        compare(canvas.rect(), 0, &n, &same);
        QVERIFY2(n > size.width() * size.height() / 2 && same > n * 99 / 100,
                 qPrintable(QStringLiteral("%1 of %2 flat pixels").arg(same).arg(n)));
        QCOMPARE(drawn.pixelColor(0, 0), QColor(Qt::white));
        QCOMPARE(drawn.pixelColor(size.width() - 1, size.height() - 1), QColor(Qt::white));
    }

    // What GNOME's image viewer and other librsvg users show (where rsvg-convert is installed): the same
    // size in pixels, and the canvas's colours where it is flat.
    void svgInLibrsvg() {
        const QString rsvg = QStandardPaths::findExecutable(QStringLiteral("rsvg-convert"));
        if (rsvg.isEmpty()) QSKIP("rsvg-convert (Debian librsvg2-bin) is not installed");
        openLatch();
        QTemporaryDir dir;
        const QString svg = dir.filePath(QStringLiteral("latch.svg")),
                      png = dir.filePath(QStringLiteral("l.png"));
        QString error;
        QVERIFY2(exportSceneImage(*scene, svg, &error), qPrintable(error));
        QCOMPARE(QProcess::execute(rsvg, {svg, QStringLiteral("-o"), png}), 0);
        const QImage shown = QImage(png).convertToFormat(QImage::Format_RGB32);
        shown.save(artifactsDir() + QStringLiteral("/export_latch_librsvg.png"));
        const QSize size = exportSize(*scene);
        QCOMPARE(shown.size(), size); // width and height in mm, at 96 dpi
        QRectF source = scene->itemsBoundingRect().adjusted(-kExportMargin, -kExportMargin, 0, 0);
        source.setSize(QSizeF(size));
        const int agree = flatAgreement(canvasImage(*scene, source), shown);
        QVERIFY2(agree >= 97, qPrintable(QStringLiteral("%1 %").arg(agree)));
    }

    // A title with markup characters (from the file name) still makes a well-formed document.
    void svgTitleFromAnyFileName() {
        openLatch();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("R&D <tree> \"1\".svg"));
        QString error;
        QVERIFY2(exportSceneImage(*scene, path, &error), qPrintable(error));
        const SvgDocument svg = parseSvg(readAll(path));
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        QCOMPARE(svg.title, QStringLiteral("R&D <tree> \"1\""));
        QVERIFY(QSvgRenderer(path).isValid());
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
        auto near = [](double a, double b) { return std::abs(a - b) < 0.002; };
        bool dashedBorder = false, dimmedEdge = false, dimmedText = false;
        for (const SvgElement& e : svg.elements) {
            if (e.name == QLatin1String("text") || e.attr("stroke") != success) continue;
            dashedBorder |= e.attr("stroke-dasharray") == QStringLiteral("6,4.5") && // {2, 1.5} x 3 px
                            near(e.strokeOpacity(), colors::kDimmedOpacity) &&
                            e.attr("fill") == colors::viewChildFill().name() &&
                            near(e.fillOpacity(), colors::kDimmedOpacity);
            dimmedEdge |= e.attr("fill") == QStringLiteral("none") &&
                          (e.attr("stroke-dasharray").isEmpty() || e.attr("stroke-dasharray") == "none") &&
                          near(e.strokeOpacity(), colors::kDimmedOpacity);
        }
        for (const SvgElement& t : svg.all("text"))
            dimmedText |= t.text == QStringLiteral("c") && near(t.fillOpacity(), 0.7);
        QVERIFY(dashedBorder);
        QVERIFY(dimmedEdge);
        QVERIFY(dimmedText);

        session->setCollapsed(node("example"), true);
        QVERIFY(exportSceneImage(*scene, path, &error));
        keepArtifact(path, QStringLiteral("export_latch_collapsed.svg"));
        svg = parseSvg(readAll(path));
        QVERIFY2(svg.error.isEmpty(), qPrintable(svg.error));
        const auto dots = svg.all("circle"); // Qt Svg writes an ellipse as round as this one as a circle
        QVERIFY(!dots.empty());
        for (const SvgElement& d : dots) {
            QVERIFY(d.attr("fill") == colors::state(State::Running).name() || d.attr("fill") == success);
            QCOMPARE(d.attr("stroke"), QStringLiteral("none"));
            QCOMPARE(d.attributes.value(QLatin1String("r")).toDouble(), 4.0);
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
