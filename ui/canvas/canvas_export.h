// Export of the canvas as an image file: SVG (vector, text stays text; Qt Svg's QSvgGenerator) or PNG
// (raster, at twice the scene's scale so that it stays crisp when zoomed or printed), on a white
// background, drawn as the scene draws itself. The file is written atomically: a failed export leaves an
// existing file as it was.
#pragma once

#include <QRectF>
#include <QString>

class QGraphicsScene;

namespace tp::ui {

constexpr double kExportMargin = 20;         // scene units around the items
constexpr int kPngScale = 2;                 // pixels per scene unit
constexpr int kMaxPngSide = 16384;           // pixels
constexpr qint64 kMaxPngBytes = 256ll << 20; // of pixels in memory

// Writes `scene`'s `source` rect (default: the items' bounding rect plus kExportMargin) to `path`, as SVG or
// PNG by its extension (.svg, .png; anything else is refused). A PNG too large at kPngScale is drawn at
// scale 1; too large even so, it is refused (SVG has no limit). Returns false with the reason in `error`
// (which may be null).
bool exportSceneImage(QGraphicsScene& scene, const QString& path, QString* error, const QRectF& source = {});

} // namespace tp::ui
