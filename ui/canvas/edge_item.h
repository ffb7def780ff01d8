// The edge from a drawn node to one of its drawn children: the layout's bezier, in the child's state colour
// (dimmed when the child was not ticked in the shown tick), so the path a tick took shows at a glance.
#pragma once

#include "layout.h"
#include "state.h"

#include <QGraphicsItem>
#include <QPainterPath>
#include <QPen>

#include <vector>

namespace tp::ui {

class NodeItem;

class EdgeItem : public QGraphicsItem {
  public:
    enum { Type = UserType + 2 };

    // `points`: 3k+1 bezier points in scene coordinates (LayoutResult::edges).
    EdgeItem(NodeItem* from, NodeItem* to, const std::vector<LayoutPoint>& points);

    int type() const override { return Type; }
    // A rebuild keeps the edge to a kept child: its parent's item and the new layout's curve.
    void setFrom(NodeItem* from) { from_ = from; }
    void setPoints(const std::vector<LayoutPoint>& points);
    QRectF boundingRect() const override { return bounds_; }
    QPainterPath shape() const override { return {}; } // never hit: clicks go to nodes or the canvas
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    NodeItem* from() const { return from_; }
    NodeItem* to() const { return to_; }
    const QPainterPath& path() const; // built on first use: a fitted overview draws straight lines only
    QColor color() const { return pen_.color(); }
    bool isDimmed() const { return dimmed_; }

    // Returns whether anything changed; then schedules a repaint of the item unless `repaint` is false
    // (the caller repaints many at once).
    bool setState(State s, bool dimmed, bool repaint = true);

  private:
    NodeItem* from_;
    NodeItem* to_;
    std::vector<LayoutPoint> points_;
    mutable QPainterPath path_;
    mutable bool pathBuilt_ = false;
    QRectF bounds_;
    QPen pen_;
    bool dimmed_ = false;
    State state_ = State::Undefined;
};

} // namespace tp::ui
