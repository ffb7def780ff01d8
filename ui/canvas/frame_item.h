// The frame of an expanded templated node (SPEC §7): a tinted outline behind the members drawn in place and
// the view children plugged into it, labelled with the instance's template and name, with a `-` badge that
// hides the instance again. The outline follows those items rank by rank (one span per rank), so nodes beside
// the instance stay outside it. Nested instances get nested frames (the scene gives outer ones wider
// margins).
#pragma once

#include <QGraphicsItem>
#include <QPainterPath>

#include <vector>

namespace tp::ui {

struct NodeStyle;

class FrameItem : public QGraphicsItem {
  public:
    enum { Type = UserType + 3 };

    struct Margins {
        double side = 6, top = 20, bottom = 6;
    };

    // `memberRects`: the scene rects of every item drawn inside the frame, nested frames' included.
    FrameItem(const NodeStyle* style, int instance, const QString& label,
              const std::vector<QRectF>& memberRects, const Margins& margins);

    int type() const override { return Type; }
    // A rebuild keeps the frame of an instance still expanded (by label): it takes the new index and, when
    // they changed, the new rects.
    void setInstance(int instance) { instance_ = instance; }
    void setMembers(const std::vector<QRectF>& memberRects, const Margins& margins);
    QRectF boundingRect() const override { return bounds_; }
    // Only the label tab is hit: a click on the frame's empty inside pans the canvas like the background.
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    int instance() const { return instance_; }
    QString label() const { return label_; }
    const QPainterPath& outline() const { return outline_; }
    // The `-` badge, in item (= scene) coordinates.
    QRectF badgeRect() const { return badge_; }
    QRectF labelRect() const { return labelRect_; }

    // Height of the label line, and the width a frame needs at its top to show `label` and the badge.
    static double labelHeight(const NodeStyle& style);
    static double labelWidth(const NodeStyle& style, const QString& label);

  private:
    const NodeStyle* style_;
    int instance_;
    QString label_;
    std::vector<QRectF> memberRects_;
    Margins margins_;
    QPainterPath outline_;
    QRectF bounds_, labelRect_, badge_;
    QPointF labelBaseline_;
};

} // namespace tp::ui
