#include "overview_map.h"

#include "node_item.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace tp::ui {
namespace {
constexpr int kLongSide = 160, kShortSide = 48, kMargin = 8, kPad = 4;
} // namespace

OverviewMap::OverviewMap(TreeCanvas* canvas) : QWidget(canvas), canvas_(canvas) {
    setObjectName("overviewMap");
    setCursor(Qt::PointingHandCursor);
    setToolTip(tr("Overview: click or drag to move the canvas (View ▸ Overview)"));
    hide();
}

void OverviewMap::setEnabledByUser(bool on) {
    wanted_ = on;
    viewMoved();
}

void OverviewMap::treeChanged() {
    const TreeScene* scene = canvas_->treeScene();
    scene_ = scene->contentRect();
    if (scene_.isEmpty()) {
        image_ = QImage();
        hide();
        return;
    }
    // The widget takes the tree's shape, its longer side kLongSide.
    const double aspect = scene_.width() / scene_.height();
    const QSize size = aspect >= 1 ? QSize(kLongSide, std::max(kShortSide, int(kLongSide / aspect)))
                                   : QSize(std::max(kShortSide, int(kLongSide * aspect)), kLongSide);
    resize(size + QSize(2 * kPad, 2 * kPad));
    image_ = QImage(size, QImage::Format_ARGB32_Premultiplied);
    image_.fill(Qt::transparent);
    const QRectF target = mapRect().translated(-kPad, -kPad);
    const double s = std::min(target.width() / scene_.width(), target.height() / scene_.height());
    // Every node at least a pixel, so that a wide row of them reads as a row. The pixels are written
    // directly (a node is a few of them; a painter's fillRect and a colour's darker() for each of 20,000
    // nodes were a few milliseconds of every edit), each fill colour made darker once.
    auto* bits = reinterpret_cast<QRgb*>(image_.bits());
    const qsizetype stride = image_.bytesPerLine() / static_cast<qsizetype>(sizeof(QRgb));
    const int w = image_.width(), h = image_.height();
    std::vector<std::pair<QRgb, QRgb>> dots; // fill colour, its dot's pixel: a handful of colours
    for (const NodeItem* n : scene->nodeItems()) {
        const QRgb fill = n->fillColor().rgba();
        auto known =
            std::find_if(dots.begin(), dots.end(), [fill](const auto& d) { return d.first == fill; });
        const QRgb dot =
            known != dots.end() ? known->second : qPremultiply(n->fillColor().darker(115).rgba());
        if (known == dots.end() && dots.size() < 64) dots.emplace_back(fill, dot); // `color:` may give many
        const QRectF r = n->mapRectToScene(n->rect());
        const double left = target.left() + (r.left() - scene_.left()) * s;
        const double top = target.top() + (r.top() - scene_.top()) * s;
        const int x0 = std::clamp(static_cast<int>(std::lround(left)), 0, w - 1);
        const int y0 = std::clamp(static_cast<int>(std::lround(top)), 0, h - 1);
        const int x1 = std::clamp(static_cast<int>(std::lround(left + r.width() * s)), x0 + 1, w);
        const int y1 = std::clamp(static_cast<int>(std::lround(top + r.height() * s)), y0 + 1, h);
        for (int y = y0; y < y1; ++y) std::fill(bits + y * stride + x0, bits + y * stride + x1, dot);
    }
    place();
    viewMoved();
}

void OverviewMap::viewMoved() {
    if (image_.isNull() || !wanted_) {
        hide();
        return;
    }
    // Shown while some of the tree is out of sight.
    const QRectF visible = canvas_->mapToScene(canvas_->viewport()->rect()).boundingRect();
    const bool fits = visible.contains(scene_.adjusted(20, 20, -20, -20));
    setVisible(!fits);
    place();
    raise();
    update();
}

void OverviewMap::place() {
    const QRect vp = canvas_->viewport()->geometry();
    move(vp.right() - width() - kMargin, vp.bottom() - height() - kMargin);
}

QRectF OverviewMap::mapRect() const {
    // The image's drawing area, centred with the tree's aspect inside the padded widget.
    const QRectF inner(kPad, kPad, width() - 2 * kPad, height() - 2 * kPad);
    if (scene_.isEmpty()) return inner;
    const double s = std::min(inner.width() / scene_.width(), inner.height() / scene_.height());
    const QSizeF size(scene_.width() * s, scene_.height() * s);
    return QRectF(inner.center() - QPointF(size.width() / 2, size.height() / 2), size);
}

QRectF OverviewMap::frameRect() const {
    const QRectF m = mapRect();
    if (scene_.isEmpty()) return {};
    const double s = m.width() / scene_.width();
    const QRectF visible = canvas_->mapToScene(canvas_->viewport()->rect()).boundingRect();
    return QRectF(m.left() + (visible.left() - scene_.left()) * s,
                  m.top() + (visible.top() - scene_.top()) * s, visible.width() * s, visible.height() * s)
        .intersected(QRectF(rect()));
}

QPointF OverviewMap::toScene(QPointF local) const {
    const QRectF m = mapRect();
    const double s = m.width() / scene_.width();
    return {scene_.left() + (local.x() - m.left()) / s, scene_.top() + (local.y() - m.top()) / s};
}

void OverviewMap::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0, 0, 0, 70), 1));
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRoundedRect(QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5), 4, 4);
    p.drawImage(QPointF(kPad, kPad), image_);
    QColor frame(40, 110, 220);
    p.setPen(QPen(frame, 1.5));
    frame.setAlpha(40);
    p.setBrush(frame);
    p.drawRect(frameRect().adjusted(0.5, 0.5, -0.5, -0.5));
}

void OverviewMap::moveCanvasTo(QPointF local) {
    canvas_->centerOnScenePoint(toScene(local));
}

void OverviewMap::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton) moveCanvasTo(e->position());
    e->accept();
}

void OverviewMap::mouseMoveEvent(QMouseEvent* e) {
    if (e->buttons() & Qt::LeftButton) moveCanvasTo(e->position());
    e->accept();
}

} // namespace tp::ui
