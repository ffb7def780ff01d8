// The buses of the wrapped wide nodes (tp::layoutWrapped): each one's trunk, the lane at the left of its
// rows and the line over each row, drawn once in the colour of edges not run yet; the children's edges drop
// from them. One item for them all (a path of straight lines), so a repaint near a few rows draws only
// their short edges and this path.
#pragma once

#include "layout.h"

#include <QGraphicsItem>
#include <QPainterPath>

#include <vector>

namespace tp::ui {

class BusItem : public QGraphicsItem {
  public:
    explicit BusItem(const std::vector<std::vector<LayoutPoint>>& lines);

    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    const QPainterPath& path() const { return path_; }

  private:
    QPainterPath path_;
    QRectF bounds_;
};

} // namespace tp::ui
