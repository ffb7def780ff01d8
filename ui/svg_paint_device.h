// A paint device that records what a QPainter draws as an SVG 1.1 document: the canvas's vector export,
// without Qt Svg (not among our dependencies). It writes what the canvas items paint: paths, rects,
// ellipses, polygons, polylines, lines, text (as <text>, so it stays text), pixmaps and images (embedded
// PNG), pens (colour, alpha, width, dashes, caps, joins, cosmetic), solid brushes with alpha, painter
// opacity, and the world transform of every element. Not written: clipping (ignored), composition modes,
// and non-solid brushes, which are filled in one colour (a gradient's first stop, a pattern's colour).
#pragma once

#include <QByteArray>
#include <QPaintDevice>
#include <QSize>
#include <QString>

#include <memory>

namespace tp::ui {

class SvgPaintEngine;

class SvgPaintDevice : public QPaintDevice {
  public:
    // `size`: the document's width, height and viewBox, in pixels (one user unit each). `dpi`: the
    // resolution point-sized fonts are resolved at; 0 means the primary screen's, so that text measures as
    // it did on screen, where the items laid it out.
    explicit SvgPaintDevice(QSize size, int dpi = 0);
    ~SvgPaintDevice() override;

    QSize size() const { return size_; }
    // The document's <title>, written when a painter begins on the device.
    void setTitle(const QString& title) { title_ = title; }
    QString title() const { return title_; }

    // The document: complete once the painter has ended (each QPainter::begin starts a new one).
    QByteArray data() const;

    QPaintEngine* paintEngine() const override;

  protected:
    int metric(PaintDeviceMetric metric) const override;

  private:
    QSize size_;
    int dpi_;
    QString title_;
    std::unique_ptr<SvgPaintEngine> engine_;
};

} // namespace tp::ui
