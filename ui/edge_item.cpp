#include "edge_item.h"

#include "colors.h"
#include "node_item.h"

#include <QPainter>

#include <QStyleOptionGraphicsItem>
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
    if (points == points_ && !path_.isEmpty()) return;
    points_ = points;
    QPainterPath path;
    if (!points.empty()) {
        path.moveTo(points[0].x, points[0].y);
        for (std::size_t i = 1; i + 2 < points.size(); i += 3)
            path.cubicTo(points[i].x, points[i].y, points[i + 1].x, points[i + 1].y, points[i + 2].x,
                         points[i + 2].y);
    }
    prepareGeometryChange();
    path_ = std::move(path);
    // Control points bound the curve, so the path's control-point rect is a safe and cheap bound.
    bounds_ = path_.controlPointRect().adjusted(-kWidth, -kWidth, kWidth, kWidth);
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
        painter->drawPath(path_);
    } else {
        painter->setPen(edgePen(state_, dimmed_, true));
        painter->drawLine(path_.elementAt(0), path_.currentPosition());
    }
}

} // namespace tp::ui
