#include "canvas_export.h"

#include "atomic_file.h"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QFont>
#include <QFontInfo>
#include <QGraphicsScene>
#include <QGuiApplication>
#include <QHash>
#include <QImage>
#include <QPainter>
#include <QRegularExpression>
#include <QScreen>
#include <QSvgGenerator>

#include <cmath>

namespace tp::ui {
namespace {

constexpr QPainter::RenderHints kHints =
    QPainter::Antialiasing | QPainter::TextAntialiasing | QPainter::SmoothPixmapTransform;

int screenDpi() {
    const QScreen* s = QGuiApplication::primaryScreen();
    return s ? qRound(s->logicalDotsPerInchY()) : 96;
}

bool fail(QString* error, const QString& reason) {
    if (error) *error = reason;
    return false;
}

bool fitsPng(QSize size) {
    return size.width() <= kMaxPngSide && size.height() <= kMaxPngSide &&
           qint64(size.width()) * size.height() * 4 <= kMaxPngBytes;
}

void render(QGraphicsScene& scene, QPainter& p, QSize target, const QRectF& source) {
    p.setRenderHints(kHints);
    p.fillRect(QRect(QPoint(), target), Qt::white);
    // Same aspect ratio on both sides (the source was rounded up to whole units).
    scene.render(&p, QRectF(QPointF(), QSizeF(target)), source, Qt::IgnoreAspectRatio);
}

// Qt Svg writes each font's family as the items asked for it. That may be a fontconfig alias ("Sans
// Serif", the default where no desktop sets a font) that browsers and image viewers do not know, and
// there is no generic fallback: they draw the names in their default font, often a serif one wider than
// the boxes. So each family becomes a list: the family the text was measured in, the one asked for, and
// the generic family.
QByteArray withFontFallbacks(const QByteArray& svg) {
    static const QRegularExpression family(QStringLiteral("font-family=\"([^\"]*)\""));
    QHash<QString, QString> lists; // an SVG holds few fonts
    QString text = QString::fromUtf8(svg), out;
    out.reserve(text.size() + text.size() / 8);
    qsizetype from = 0;
    for (auto it = family.globalMatch(text); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        const QString asked = m.captured(1);
        QString& list = lists[asked];
        if (list.isEmpty()) {
            const QFontInfo info{QFont(asked)};
            QStringList names{info.family().toHtmlEscaped(), asked}; // `asked` as Qt wrote it
            names.removeDuplicates();
            for (QString& n : names)
                n = QLatin1Char('\'') + QString(n).remove(QLatin1Char('\'')) + QLatin1Char('\'');
            list = names.join(QStringLiteral(", ")) +
                   (info.fixedPitch() ? QStringLiteral(", monospace") : QStringLiteral(", sans-serif"));
        }
        out += QStringView(text).mid(from, m.capturedStart() - from);
        out += QStringLiteral("font-family=\"%1\"").arg(list);
        from = m.capturedEnd();
    }
    out += QStringView(text).mid(from);
    return out.toUtf8();
}

QByteArray renderSvg(QGraphicsScene& scene, QSize size, const QRectF& source, const QString& title) {
    QBuffer buffer;
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    // Fonts resolve at the screen's resolution, so that text measures as it did where the items laid it
    // out; width and height are written in mm from it, the viewBox in pixels.
    generator.setResolution(screenDpi());
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(), size));
    // Qt 6.4 writes the title as it is: a file named "R&D.svg" would not read as XML.
    generator.setTitle(title.toHtmlEscaped());
    generator.setDescription(QStringLiteral("A behavior tree drawn by Treeplate"));
    QPainter p(&generator);
    render(scene, p, size, source);
    p.end();
    return withFontFallbacks(buffer.data());
}

// The commit either replaces the file whole or leaves the old one.
bool writeImage(const QString& path, QString* error, const std::function<bool(QIODevice&)>& write) {
    QString reason;
    if (writeFileAtomically(path, write, &reason)) return true;
    return fail(error, QStringLiteral("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), reason));
}

} // namespace

bool exportSceneImage(QGraphicsScene& scene, const QString& path, QString* error, const QRectF& sourceRect) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("svg") && suffix != QLatin1String("png")) {
        if (suffix.isEmpty())
            return fail(error, QStringLiteral("%1 has no extension: name it .svg or .png.")
                                   .arg(QDir::toNativeSeparators(path)));
        return fail(error, QStringLiteral("Cannot export as .%1: choose .svg or .png.").arg(suffix));
    }
    QRectF source = sourceRect;
    if (source.isEmpty()) {
        source = scene.itemsBoundingRect();
        if (source.isEmpty())
            return fail(error, QStringLiteral("The canvas is empty: there is nothing to export."));
        source.adjust(-kExportMargin, -kExportMargin, kExportMargin, kExportMargin);
    }
    // Whole units, so that every scale gives whole pixels.
    const QSize size(static_cast<int>(std::ceil(source.width())),
                     static_cast<int>(std::ceil(source.height())));
    source.setSize(QSizeF(size));

    if (suffix == QLatin1String("svg")) {
        const QByteArray svg = renderSvg(scene, size, source, QFileInfo(path).completeBaseName());
        return writeImage(path, error, [&](QIODevice& f) { return f.write(svg) == svg.size(); });
    }

    const int scale = fitsPng(size * kPngScale) ? kPngScale : 1;
    if (!fitsPng(size * scale))
        return fail(error, QStringLiteral("The image would be %1 × %2 pixels, too large for PNG (at most %3 "
                                          "on a side and %4 MB): export as SVG instead.")
                               .arg(size.width())
                               .arg(size.height())
                               .arg(kMaxPngSide)
                               .arg(kMaxPngBytes >> 20));
    QImage image(size * scale, QImage::Format_RGB32);
    if (image.isNull())
        return fail(error, QStringLiteral("Not enough memory for the image: export as SVG instead."));
    // Fonts resolve at the image's resolution: the screen's while drawing, so that text fits the boxes the
    // items measured on screen; then that of the canvas at 96 dpi, for the printed size.
    auto setDpi = [&image](double dpi) {
        image.setDotsPerMeterX(qRound(dpi / 0.0254));
        image.setDotsPerMeterY(qRound(dpi / 0.0254));
    };
    setDpi(screenDpi());
    {
        QPainter p(&image);
        render(scene, p, image.size(), source);
    }
    setDpi(96.0 * scale);
    return writeImage(path, error, [&](QIODevice& f) { return image.save(&f, "PNG"); });
}

} // namespace tp::ui
