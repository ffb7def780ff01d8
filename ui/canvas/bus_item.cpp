#include "bus_item.h"

#include "colors.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace tp::ui {
namespace {
constexpr double kWidth = 2.0; // as an edge
} // namespace

BusItem::BusItem(const std::vector<std::vector<LayoutPoint>>& lines) {
    setAcceptedMouseButtons(Qt::NoButton);
    for (const std::vector<LayoutPoint>& line : lines) {
        if (line.empty()) continue;
        // Straight segments: their ends are all that is drawn.
        path_.moveTo(line.front().x, line.front().y);
        path_.lineTo(line.back().x, line.back().y);
    }
    bounds_ = path_.boundingRect().adjusted(-kWidth, -kWidth, kWidth, kWidth);
}

void BusItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    if (lod < 0.05) return; // as the edges: the nodes alone show the shape
    QPen pen(colors::state(State::Undefined), lod >= 0.3 ? kWidth : 0.0);
    pen.setCapStyle(Qt::FlatCap);
    painter->setRenderHint(QPainter::Antialiasing, false); // horizontal and vertical lines
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path_);
}

} // namespace tp::ui
