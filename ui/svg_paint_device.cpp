#include "svg_paint_device.h"

#include <QBuffer>
#include <QFont>
#include <QFontInfo>
#include <QGradient>
#include <QGuiApplication>
#include <QImage>
#include <QPaintEngine>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QScreen>

#include <climits>
#include <cmath>

namespace tp::ui {
namespace {

int screenDpi() {
    const QScreen* s = QGuiApplication::primaryScreen();
    return s ? qRound(s->logicalDotsPerInchY()) : 96;
}

// Shortest decimal with `decimals` places at most: coordinates to a thousandth of a pixel, matrix
// coefficients to a millionth.
void appendNumber(QByteArray& out, double v, int decimals = 3) {
    const double scale = decimals == 3 ? 1e3 : std::pow(10.0, decimals);
    const double r = std::isfinite(v) ? std::round(v * scale) / scale : 0.0;
    if (r == 0) {
        out += '0';
        return;
    }
    QByteArray s = QByteArray::number(r, 'f', decimals);
    while (s.endsWith('0')) s.chop(1);
    if (s.endsWith('.')) s.chop(1);
    out += s;
}

void appendAttribute(QByteArray& out, const char* name, double v) {
    out += ' ';
    out += name;
    out += "=\"";
    appendNumber(out, v);
    out += '"';
}

void appendPoint(QByteArray& out, QPointF p) {
    appendNumber(out, p.x());
    out += ' ';
    appendNumber(out, p.y());
}

// XML text or attribute content: the five markup characters escaped, characters XML 1.0 forbids dropped.
QByteArray escaped(const QString& s) {
    QString out;
    out.reserve(s.size());
    for (QChar c : s) {
        switch (c.unicode()) {
        case '&':
            out += QLatin1String("&amp;");
            break;
        case '<':
            out += QLatin1String("&lt;");
            break;
        case '>':
            out += QLatin1String("&gt;");
            break;
        case '"':
            out += QLatin1String("&quot;");
            break;
        case '\'':
            out += QLatin1String("&apos;");
            break;
        default:
            if ((c.unicode() < 0x20 && c != u'\t' && c != u'\n' && c != u'\r') || c.unicode() >= 0xfffe)
                break;
            out += c;
        }
    }
    return out.toUtf8();
}

// Non-solid brushes are filled in one colour: a gradient's first stop, a pattern's or texture's colour.
QColor solidColor(const QBrush& b) {
    if (const QGradient* g = b.gradient(); g && !g->stops().isEmpty()) return g->stops().front().second;
    return b.color();
}

// `name="#rrggbb"`, and `name-opacity` when the colour's alpha and the painter's opacity are not opaque.
void appendPaint(QByteArray& out, const char* name, const QColor& c, double opacity) {
    out += ' ';
    out += name;
    out += "=\"";
    out += c.name(QColor::HexRgb).toLatin1();
    out += '"';
    const double a = c.alphaF() * opacity;
    if (a < 1) {
        out += ' ';
        out += name;
        out += "-opacity=\"";
        appendNumber(out, a);
        out += '"';
    }
}

const char* genericFamily(const QFont& f) {
    switch (f.styleHint()) {
    case QFont::Serif:
        return "serif";
    case QFont::TypeWriter:
        return "monospace";
    case QFont::Cursive:
        return "cursive";
    case QFont::Fantasy:
        return "fantasy";
    default:
        return f.fixedPitch() ? "monospace" : "sans-serif";
    }
}

QPaintEngine::PaintEngineFeatures svgFeatures() {
    using E = QPaintEngine;
    // Everything but what SVG 1.1 cannot say (or we do not write): Qt then emulates those by rasterizing.
    return E::PaintEngineFeatures(E::AllFeatures) &
           ~E::PaintEngineFeatures(E::PerspectiveTransform | E::PorterDuff | E::BlendModes |
                                   E::RasterOpModes);
}

} // namespace

// Every primitive becomes one element with its own paint attributes and transform, which are recomputed
// only when the painter's state changes.
class SvgPaintEngine final : public QPaintEngine {
  public:
    explicit SvgPaintEngine(const SvgPaintDevice* device) : QPaintEngine(svgFeatures()), device_(device) {}

    const QByteArray& document() const { return out_; }

    bool begin(QPaintDevice* device) override;
    bool end() override;
    void updateState(const QPaintEngineState& s) override;
    Type type() const override { return User; }

    void drawRects(const QRectF* rects, int count) override;
    void drawRects(const QRect* rects, int count) override;
    void drawLines(const QLineF* lines, int count) override;
    void drawLines(const QLine* lines, int count) override;
    void drawEllipse(const QRectF& r) override;
    void drawEllipse(const QRect& r) override { drawEllipse(QRectF(r)); }
    void drawPath(const QPainterPath& path) override;
    void drawPolygon(const QPointF* points, int count, PolygonDrawMode mode) override;
    void drawPolygon(const QPoint* points, int count, PolygonDrawMode mode) override;
    void drawPixmap(const QRectF& r, const QPixmap& pm, const QRectF& sr) override;
    void drawImage(const QRectF& r, const QImage& image, const QRectF& sr,
                   Qt::ImageConversionFlags flags = Qt::AutoColor) override;
    void drawTextItem(const QPointF& p, const QTextItem& item) override;

  private:
    bool hasPen() const { return pen_.style() != Qt::NoPen && pen_.brush().style() != Qt::NoBrush; }
    bool hasBrush() const { return brush_.style() != Qt::NoBrush; }
    const QByteArray& strokeAttributes();
    const QByteArray& fillAttributes();
    const QByteArray& fontFamilyAttribute(const QFont& f);
    // Ends the element opened by the caller: paint, transform, "/>".
    void finishShape(bool filled, bool evenOdd = false);

    const SvgPaintDevice* device_;
    QByteArray out_;
    QPen pen_;
    QBrush brush_;
    QTransform transform_;
    double opacity_ = 1;
    bool antialiased_ = false;
    QByteArray stroke_, fill_, transformAttribute_;
    QFont lastFont_;
    QByteArray family_; // lastFont_'s
    bool strokeDirty_ = true, fillDirty_ = true;
};

bool SvgPaintEngine::begin(QPaintDevice*) {
    pen_ = QPen();
    brush_ = QBrush();
    transform_ = QTransform();
    transformAttribute_.clear();
    opacity_ = 1;
    antialiased_ = false;
    strokeDirty_ = fillDirty_ = true;
    const QSize size = device_->size();
    out_.clear();
    out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
            "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
            "version=\"1.1\"";
    appendAttribute(out_, "width", size.width());
    appendAttribute(out_, "height", size.height());
    out_ += " viewBox=\"0 0 " + QByteArray::number(size.width()) + ' ' + QByteArray::number(size.height()) +
            "\">\n";
    if (!device_->title().isEmpty()) out_ += "<title>" + escaped(device_->title()) + "</title>\n";
    return true;
}

bool SvgPaintEngine::end() {
    out_ += "</svg>\n";
    return true;
}

void SvgPaintEngine::updateState(const QPaintEngineState& s) {
    const DirtyFlags dirty = s.state();
    if (dirty & DirtyPen) {
        pen_ = s.pen();
        strokeDirty_ = true;
    }
    if (dirty & DirtyBrush) {
        brush_ = s.brush();
        fillDirty_ = true;
    }
    if (dirty & DirtyOpacity) {
        opacity_ = s.opacity();
        strokeDirty_ = fillDirty_ = true;
    }
    if (dirty & DirtyHints) antialiased_ = s.renderHints().testFlag(QPainter::Antialiasing);
    if (dirty & DirtyTransform) {
        transform_ = s.transform();
        strokeDirty_ = true; // a cosmetic pen's width depends on it
        transformAttribute_.clear();
        if (!transform_.isIdentity()) {
            // SVG's matrix(a b c d e f) maps (x, y) to (a x + c y + e, b x + d y + f).
            QByteArray& t = transformAttribute_;
            t += " transform=\"matrix(";
            for (double v : {transform_.m11(), transform_.m12(), transform_.m21(), transform_.m22()}) {
                appendNumber(t, v, 6);
                t += ' ';
            }
            appendPoint(t, {transform_.dx(), transform_.dy()});
            t += ")\"";
        }
    }
    // Clipping, the background and composition modes are not written.
}

const QByteArray& SvgPaintEngine::strokeAttributes() {
    if (!strokeDirty_) return stroke_;
    strokeDirty_ = false;
    stroke_.clear();
    if (!hasPen()) {
        stroke_ = " stroke=\"none\"";
        return stroke_;
    }
    appendPaint(stroke_, "stroke", solidColor(pen_.brush()), opacity_);
    // A cosmetic pen is as wide in pixels whatever the transform. SVG 1.1 has no non-scaling stroke:
    // undo the element's (uniform part of the) scale instead.
    double width = pen_.widthF(), unit = 1;
    if (pen_.isCosmetic()) {
        if (width == 0) width = 1;
        const double scale = std::sqrt(std::abs(transform_.determinant()));
        if (scale > 0) unit = 1 / scale;
    }
    appendAttribute(stroke_, "stroke-width", width * unit);
    if (pen_.style() != Qt::SolidLine) {
        // Qt's dashes are in pen widths (a thin pen's in pixels).
        const double dash = std::max(width, 1.0) * unit;
        stroke_ += " stroke-dasharray=\"";
        const QList<qreal> pattern = pen_.dashPattern();
        for (qsizetype i = 0; i < pattern.size(); ++i) {
            if (i) stroke_ += ' ';
            appendNumber(stroke_, pattern[i] * dash);
        }
        stroke_ += '"';
        if (pen_.dashOffset() != 0) appendAttribute(stroke_, "stroke-dashoffset", pen_.dashOffset() * dash);
    }
    switch (pen_.capStyle()) {
    case Qt::SquareCap:
        stroke_ += " stroke-linecap=\"square\"";
        break;
    case Qt::RoundCap:
        stroke_ += " stroke-linecap=\"round\"";
        break;
    default:
        break; // butt, SVG's default
    }
    switch (pen_.joinStyle()) {
    case Qt::RoundJoin:
        stroke_ += " stroke-linejoin=\"round\"";
        break;
    case Qt::MiterJoin:
    case Qt::SvgMiterJoin:
        // Qt measures the limit from the join point, SVG across the whole miter: twice as long.
        appendAttribute(stroke_, "stroke-miterlimit", std::max(1.0, 2 * pen_.miterLimit()));
        break;
    default:
        stroke_ += " stroke-linejoin=\"bevel\""; // Qt's default, not SVG's
        break;
    }
    return stroke_;
}

const QByteArray& SvgPaintEngine::fillAttributes() {
    if (!fillDirty_) return fill_;
    fillDirty_ = false;
    fill_.clear();
    if (hasBrush())
        appendPaint(fill_, "fill", solidColor(brush_), opacity_);
    else
        fill_ = " fill=\"none\"";
    return fill_;
}

// The family the text was measured in (the requested one may be an alias like "Sans Serif" that other
// programs do not know), the requested one, and a generic fallback. Cached: text comes in few fonts.
const QByteArray& SvgPaintEngine::fontFamilyAttribute(const QFont& f) {
    if (!family_.isEmpty() && f == lastFont_) return family_;
    lastFont_ = f;
    QStringList families{QFontInfo(f).family(), f.family()};
    families.removeDuplicates();
    QString list;
    for (QString family : families) {
        family.remove(QLatin1Char('\'')).remove(QLatin1Char('"'));
        if (!family.isEmpty()) list += QLatin1Char('\'') + family + QStringLiteral("', ");
    }
    family_ = " font-family=\"" + escaped(list) + genericFamily(f) + '"';
    return family_;
}

void SvgPaintEngine::finishShape(bool filled, bool evenOdd) {
    out_ += filled ? fillAttributes() : QByteArray(" fill=\"none\"");
    if (filled && evenOdd && hasBrush()) out_ += " fill-rule=\"evenodd\"";
    out_ += strokeAttributes();
    if (!antialiased_) out_ += " shape-rendering=\"crispEdges\"";
    out_ += transformAttribute_;
    out_ += "/>\n";
}

void SvgPaintEngine::drawRects(const QRectF* rects, int count) {
    if (!hasPen() && !hasBrush()) return;
    for (int i = 0; i < count; ++i) {
        const QRectF r = rects[i].normalized();
        out_ += "<rect";
        appendAttribute(out_, "x", r.x());
        appendAttribute(out_, "y", r.y());
        appendAttribute(out_, "width", r.width());
        appendAttribute(out_, "height", r.height());
        finishShape(true);
    }
}

void SvgPaintEngine::drawRects(const QRect* rects, int count) {
    for (int i = 0; i < count; ++i) {
        const QRectF r(rects[i]);
        drawRects(&r, 1);
    }
}

void SvgPaintEngine::drawLines(const QLineF* lines, int count) {
    if (!hasPen()) return;
    for (int i = 0; i < count; ++i) {
        out_ += "<line";
        appendAttribute(out_, "x1", lines[i].x1());
        appendAttribute(out_, "y1", lines[i].y1());
        appendAttribute(out_, "x2", lines[i].x2());
        appendAttribute(out_, "y2", lines[i].y2());
        finishShape(false);
    }
}

void SvgPaintEngine::drawLines(const QLine* lines, int count) {
    for (int i = 0; i < count; ++i) {
        const QLineF l(lines[i]);
        drawLines(&l, 1);
    }
}

void SvgPaintEngine::drawEllipse(const QRectF& rect) {
    if (!hasPen() && !hasBrush()) return;
    const QRectF r = rect.normalized();
    out_ += "<ellipse";
    appendAttribute(out_, "cx", r.center().x());
    appendAttribute(out_, "cy", r.center().y());
    appendAttribute(out_, "rx", r.width() / 2);
    appendAttribute(out_, "ry", r.height() / 2);
    finishShape(true);
}

void SvgPaintEngine::drawPath(const QPainterPath& path) {
    if (path.isEmpty() || (!hasPen() && !hasBrush())) return;
    out_ += "<path d=\"";
    // Qt closes a subpath by a line back to its start; SVG needs a Z as well, or the stroke gets caps
    // there instead of a join.
    QPointF start, last;
    int subpathLength = 0;
    auto closeIfBack = [&] {
        if (subpathLength > 1 && last == start) out_ += 'Z';
    };
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element& e = path.elementAt(i);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            closeIfBack();
            out_ += 'M';
            start = e;
            subpathLength = 0;
            break;
        case QPainterPath::LineToElement:
            out_ += 'L';
            break;
        case QPainterPath::CurveToElement:
            out_ += 'C';
            break;
        case QPainterPath::CurveToDataElement:
            out_ += ' ';
            break;
        }
        appendPoint(out_, e);
        last = e;
        ++subpathLength;
    }
    closeIfBack();
    out_ += '"';
    finishShape(true, path.fillRule() == Qt::OddEvenFill);
}

void SvgPaintEngine::drawPolygon(const QPointF* points, int count, PolygonDrawMode mode) {
    const bool polyline = mode == PolylineMode;
    if (count < 2 || (!hasPen() && (polyline || !hasBrush()))) return;
    out_ += polyline ? "<polyline points=\"" : "<polygon points=\"";
    for (int i = 0; i < count; ++i) {
        if (i) out_ += ' ';
        appendNumber(out_, points[i].x());
        out_ += ',';
        appendNumber(out_, points[i].y());
    }
    out_ += '"';
    finishShape(!polyline, mode == OddEvenMode);
}

void SvgPaintEngine::drawPolygon(const QPoint* points, int count, PolygonDrawMode mode) {
    QList<QPointF> pts;
    pts.reserve(count);
    for (int i = 0; i < count; ++i) pts.append(QPointF(points[i]));
    drawPolygon(pts.constData(), count, mode);
}

void SvgPaintEngine::drawPixmap(const QRectF& r, const QPixmap& pm, const QRectF& sr) {
    drawImage(r, pm.toImage(), sr);
}

void SvgPaintEngine::drawImage(const QRectF& r, const QImage& image, const QRectF& sr,
                               Qt::ImageConversionFlags) {
    if (image.isNull() || r.isEmpty()) return;
    const QImage part = sr == QRectF(image.rect()) ? image : image.copy(sr.toAlignedRect());
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!part.save(&buffer, "PNG")) return;
    out_ += "<image";
    appendAttribute(out_, "x", r.x());
    appendAttribute(out_, "y", r.y());
    appendAttribute(out_, "width", r.width());
    appendAttribute(out_, "height", r.height());
    out_ += " preserveAspectRatio=\"none\"";
    if (opacity_ < 1) appendAttribute(out_, "opacity", opacity_);
    out_ += transformAttribute_;
    out_ += " xlink:href=\"data:image/png;base64,";
    out_ += png.toBase64();
    out_ += "\"/>\n";
}

void SvgPaintEngine::drawTextItem(const QPointF& p, const QTextItem& item) {
    const QString text = item.text();
    if (text.isEmpty() || !hasPen()) return;
    const QFont f = item.font();
    // `p` is the left end of the baseline, which is where SVG puts text too.
    out_ += "<text";
    appendAttribute(out_, "x", p.x());
    appendAttribute(out_, "y", p.y());
    out_ += fontFamilyAttribute(f);
    appendAttribute(out_, "font-size",
                    f.pixelSize() > 0 ? f.pixelSize() : f.pointSizeF() * device_->logicalDpiY() / 72.0);
    if (f.weight() != QFont::Normal) out_ += " font-weight=\"" + QByteArray::number(f.weight()) + '"';
    if (f.style() == QFont::StyleItalic) out_ += " font-style=\"italic\"";
    if (f.style() == QFont::StyleOblique) out_ += " font-style=\"oblique\"";
    appendPaint(out_, "fill", solidColor(pen_.brush()), opacity_);
    out_ += transformAttribute_;
    // Runs of spaces matter ("=>  name").
    out_ += " xml:space=\"preserve\">" + escaped(text) + "</text>\n";
}

SvgPaintDevice::SvgPaintDevice(QSize size, int dpi)
    : size_(size), dpi_(dpi > 0 ? dpi : screenDpi()), engine_(std::make_unique<SvgPaintEngine>(this)) {}

SvgPaintDevice::~SvgPaintDevice() = default;

QByteArray SvgPaintDevice::data() const {
    return engine_->document();
}

QPaintEngine* SvgPaintDevice::paintEngine() const {
    return engine_.get();
}

int SvgPaintDevice::metric(PaintDeviceMetric metric) const {
    switch (metric) {
    case PdmWidth:
        return size_.width();
    case PdmHeight:
        return size_.height();
    case PdmWidthMM:
        return qRound(size_.width() * 25.4 / dpi_);
    case PdmHeightMM:
        return qRound(size_.height() * 25.4 / dpi_);
    case PdmNumColors:
        return INT_MAX;
    case PdmDepth:
        return 32;
    case PdmDpiX:
    case PdmDpiY:
    case PdmPhysicalDpiX:
    case PdmPhysicalDpiY:
        return dpi_;
    case PdmDevicePixelRatio:
        return 1;
    case PdmDevicePixelRatioScaled:
        return qRound(devicePixelRatioFScale());
    }
    return QPaintDevice::metric(metric);
}

} // namespace tp::ui
