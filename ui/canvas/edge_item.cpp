#include "edge_item.h"

#include "colors.h"
#include "node_item.h"

#include <QPainter>

#include <QStyleOptionGraphicsItem>
#include <algorithm>
#include <array>

namespace tp::ui {
namespace {

constexpr double kWidth = 2.0;

// The eight pens (state x dimmed), shared by every edge: a tick only swaps references.
// The sixteen pens (state x dimmed x cosmetic), shared by every edge: a tick only swaps references. Zoomed
// far out a 2-unit pen would vanish: the cosmetic ones stay one pixel wide.
const QPen& edgePen(State s, bool dimmed, bool cosmetic = false) {
    static const std::array<QPen, 16> pens = [] {
        std::array<QPen, 16> out;
        for (int i = 0; i < 16; ++i) {
            QColor c = colors::state(static_cast<State>(i / 4));
            if (i % 2) c.setAlphaF(colors::kDimmedOpacity);
            out[i] = QPen(c, (i / 2) % 2 ? 0.0 : kWidth);
            out[i].setCapStyle(Qt::RoundCap);
        }
        return out;
    }();
    return pens[static_cast<int>(s) * 4 + cosmetic * 2 + dimmed];
}

} // namespace

EdgeItem::EdgeItem(NodeItem* from, NodeItem* to, const std::vector<LayoutPoint>& points)
    : from_(from), to_(to), pen_(edgePen(State::Undefined, false)) {
    setAcceptedMouseButtons(Qt::NoButton);
    setPoints(points);
}

void EdgeItem::setPoints(const std::vector<LayoutPoint>& points) {
    if (points == points_ && !points_.empty()) return;
    prepareGeometryChange();
    points_ = points;
    pathBuilt_ = false;
    path_ = QPainterPath();
    // Control points bound the curve, so their rect is a safe and cheap bound.
    double left = 0, top = 0, right = 0, bottom = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const LayoutPoint& p = points_[i];
        left = i ? std::min(left, p.x) : p.x;
        right = i ? std::max(right, p.x) : p.x;
        top = i ? std::min(top, p.y) : p.y;
        bottom = i ? std::max(bottom, p.y) : p.y;
    }
    bounds_ = QRectF(QPointF(left, top), QPointF(right, bottom)).adjusted(-kWidth, -kWidth, kWidth, kWidth);
}

const QPainterPath& EdgeItem::path() const {
    if (!pathBuilt_) {
        pathBuilt_ = true;
        if (!points_.empty()) {
            path_.moveTo(points_[0].x, points_[0].y);
            for (std::size_t i = 1; i + 2 < points_.size(); i += 3)
                path_.cubicTo(points_[i].x, points_[i].y, points_[i + 1].x, points_[i + 1].y,
                              points_[i + 2].x, points_[i + 2].y);
        }
    }
    return path_;
}

bool EdgeItem::setState(State s, bool dimmed, bool repaint) {
    if (s == state_ && dimmed == dimmed_) return false;
    state_ = s;
    dimmed_ = dimmed;
    pen_ = edgePen(s, dimmed);
    if (repaint) update();
    return true;
}

void EdgeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    painter->setBrush(Qt::NoBrush);
    // Zoomed far out a curve is not worth its cost: a straight, aliased, one-pixel line (as the nodes do).
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    if (lod < 0.05) return; // a rank gap of two pixels: the nodes alone show the shape
    const bool detailed = lod >= kTextLod;
    painter->setRenderHint(QPainter::Antialiasing, detailed);
    if (detailed) {
        painter->setPen(pen_);
        painter->drawPath(path());
    } else if (!points_.empty()) {
        painter->setPen(edgePen(state_, dimmed_, true));
        painter->drawLine(QPointF(points_.front().x, points_.front().y),
                          QPointF(points_.back().x, points_.back().y));
    }
}

} // namespace tp::ui
