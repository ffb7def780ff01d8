#include "frame_item.h"

#include "colors.h"
#include "node_item.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <optional>

namespace tp::ui {
namespace {

constexpr double kRadius = 8;
constexpr double kLabelGap = 4; // between the label and the badge, and around them

struct Band {
    double cy, left, top, right, bottom;
};

// The members' extent on each rank (items of one rank share their centre's y), top to bottom.
std::vector<Band> bandsOf(const std::vector<QRectF>& rects) {
    std::vector<QRectF> sorted = rects;
    std::sort(sorted.begin(), sorted.end(),
              [](const QRectF& a, const QRectF& b) { return a.center().y() < b.center().y(); });
    std::vector<Band> bands;
    for (const QRectF& r : sorted) {
        if (bands.empty() || std::abs(r.center().y() - bands.back().cy) > 1.0) {
            bands.push_back({r.center().y(), r.left(), r.top(), r.right(), r.bottom()});
            continue;
        }
        Band& b = bands.back();
        b.left = std::min(b.left, r.left());
        b.right = std::max(b.right, r.right());
        b.top = std::min(b.top, r.top());
        b.bottom = std::max(b.bottom, r.bottom());
    }
    return bands;
}

// A closed polygon with its corners rounded (radius capped at half of the shorter adjacent edge).
QPainterPath roundedPolygon(const std::vector<QPointF>& pts, double radius) {
    QPainterPath path;
    const std::size_t n = pts.size();
    if (n < 3) return path;
    auto towards = [](QPointF from, QPointF to, double d) {
        const QPointF v = to - from;
        const double len = std::hypot(v.x(), v.y());
        return len > 0 ? from + v * (std::min(d, len / 2) / len) : from;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const QPointF prev = pts[(i + n - 1) % n], cur = pts[i], next = pts[(i + 1) % n];
        const QPointF a = towards(cur, prev, radius), b = towards(cur, next, radius);
        if (i == 0)
            path.moveTo(a);
        else
            path.lineTo(a);
        path.quadTo(cur, b);
    }
    path.closeSubpath();
    return path;
}

// The outline of rank bands stacked top to bottom, each reaching up to the one above: down the right
// sides, back up the left sides. Collinear points are dropped so that every corner gets rounded.
std::vector<QPointF> staircase(const std::vector<QRectF>& bands) {
    std::vector<QPointF> pts;
    auto add = [&pts](QPointF p) {
        if (!pts.empty() && pts.back() == p) return;
        if (pts.size() >= 2) {
            const QPointF a = pts[pts.size() - 2], b = pts.back();
            const bool collinear = (a.x() == b.x() && b.x() == p.x()) || (a.y() == b.y() && b.y() == p.y());
            if (collinear)
                pts.back() = p;
            else
                pts.push_back(p);
            return;
        }
        pts.push_back(p);
    };
    add(bands.front().topLeft());
    for (const QRectF& b : bands) {
        add(QPointF(b.right(), b.top()));
        add(b.bottomRight());
    }
    for (auto it = bands.rbegin(); it != bands.rend(); ++it) {
        add(it->bottomLeft());
        add(it->topLeft());
    }
    // The last point may close a straight line through the first.
    while (pts.size() > 3 && pts.back() == pts.front()) pts.pop_back();
    return pts;
}

// The offset that moves every rect of `from` onto the rect of `to` at the same index, if one does (sizes
// equal, within rounding: positions come from sums of widths).
std::optional<QPointF> shiftBetween(const std::vector<QRectF>& from, const std::vector<QRectF>& to) {
    if (from.size() != to.size() || from.empty()) return std::nullopt;
    const QPointF d = to.front().topLeft() - from.front().topLeft();
    constexpr double eps = 1e-6;
    auto near = [](double a, double b) { return std::abs(a - b) <= eps * std::max(1.0, std::abs(a)); };
    for (std::size_t i = 0; i < from.size(); ++i) {
        const QRectF &a = from[i], &b = to[i];
        if (!near(a.left() + d.x(), b.left()) || !near(a.top() + d.y(), b.top()) ||
            !near(a.width(), b.width()) || !near(a.height(), b.height()))
            return std::nullopt;
    }
    return d;
}

} // namespace

double FrameItem::labelHeight(const NodeStyle& style) {
    return std::max(style.templ.metrics.height(), style.badgeSize) + 2;
}

double FrameItem::labelWidth(const NodeStyle& style, const QString& label) {
    return style.templ.width(label) + 3 * kLabelGap + style.badgeSize;
}

FrameItem::FrameItem(const NodeStyle* style, int instance, const QString& label,
                     const std::vector<QRectF>& memberRects, const Margins& m)
    : style_(style), instance_(instance), label_(label) {
    setAcceptedMouseButtons(Qt::LeftButton);
    setMembers(memberRects, m);
}

void FrameItem::setMembers(const std::vector<QRectF>& memberRects, const Margins& m) {
    const bool sameMargins = m.side == margins_.side && m.top == margins_.top && m.bottom == margins_.bottom;
    if (!outline_.isEmpty() && sameMargins && memberRects == memberRects_) return;
    prepareGeometryChange();
    // An edit elsewhere shifts whole frames: their outline moves along instead of being traced again
    // (tracing a few hundred frames was a tenth of an edit at 20,000 nodes).
    if (!outline_.isEmpty() && sameMargins) {
        if (const std::optional<QPointF> d = shiftBetween(memberRects_, memberRects)) {
            memberRects_ = memberRects;
            outline_.translate(*d);
            bounds_.translate(*d);
            labelRect_.translate(*d);
            badge_.translate(*d);
            labelBaseline_ += *d;
            return;
        }
    }
    memberRects_ = memberRects;
    margins_ = m;
    outline_ = QPainterPath();
    bounds_ = labelRect_ = badge_ = QRectF();
    const std::vector<Band> ranks = bandsOf(memberRects);
    if (ranks.empty()) return;
    // One rect per rank, from the bottom of the one above (the first: the label's room above the root).
    std::vector<QRectF> bands;
    double top = ranks.front().top - m.top;
    for (std::size_t i = 0; i < ranks.size(); ++i) {
        const Band& b = ranks[i];
        bands.emplace_back(QPointF(b.left - m.side, top), QPointF(b.right + m.side, b.bottom + m.bottom));
        top = bands.back().bottom();
    }
    outline_ = roundedPolygon(staircase(bands), kRadius);
    const QRectF first = bands.front();
    const double lh = labelHeight(*style_);
    labelRect_ =
        QRectF(first.left() + kLabelGap, first.top() + kLabelGap / 2, labelWidth(*style_, label_), lh);
    const double s = style_->badgeSize;
    badge_ = QRectF(labelRect_.right() - kLabelGap - s, labelRect_.center().y() - s / 2, s, s);
    labelBaseline_ =
        QPointF(labelRect_.left() + kLabelGap, labelRect_.center().y() + style_->templ.metrics.ascent() / 2 -
                                                   style_->templ.metrics.descent() / 2);
    bounds_ = outline_.boundingRect().adjusted(-1, -1, 1, 1);
}

QPainterPath FrameItem::shape() const {
    QPainterPath p;
    p.addRect(labelRect_);
    return p;
}

void FrameItem::paint(QPainter* p, const QStyleOptionGraphicsItem* option, QWidget*) {
    // Zoomed out as far as the nodes draw no text, the label is unreadable too: the tinted outline and the
    // badge (it still takes clicks) alone, aliased (hundreds of frames in a fitted view of a large tree).
    const bool detailed = option->levelOfDetailFromTransform(p->worldTransform()) >= kTextLod;
    p->setRenderHint(QPainter::Antialiasing, detailed);
    p->setPen(detailed ? QPen(colors::frameBorder(), 1.5) : QPen(colors::frameBorder(), 0));
    p->setBrush(colors::frameFill());
    p->drawPath(outline_);
    // The `-` badge: hide the instance again.
    p->setPen(Qt::NoPen);
    p->setBrush(colors::templateAccent());
    if (!detailed) {
        p->drawRect(badge_);
        return;
    }
    p->drawRoundedRect(badge_, 3, 3);
    p->setPen(style_->badgePen);
    const QPointF c = badge_.center();
    const double a = badge_.width() * 0.28;
    p->drawLine(QPointF(c.x() - a, c.y()), QPointF(c.x() + a, c.y()));
    p->setFont(style_->templ.font);
    p->setPen(style_->templatePen);
    p->drawText(labelBaseline_, label_);
}

} // namespace tp::ui
