#include "canvas_export.h"

#include "atomic_file.h"

#include "svg_paint_device.h"

#include <QDir>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QScreen>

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

QByteArray renderSvg(QGraphicsScene& scene, QSize size, const QRectF& source, const QString& title) {
    SvgPaintDevice device(size);
    device.setTitle(title);
    QPainter p(&device);
    render(scene, p, size, source);
    p.end();
    return device.data();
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
