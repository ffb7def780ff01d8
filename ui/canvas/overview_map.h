// The overview in the canvas's bottom right corner: the whole tree drawn small (every node a dot in its fill
// colour) with the part the canvas shows framed. Click or drag in it to move the canvas there. It is shown
// while the tree does not fit in the canvas (and View ▸ Overview is on), and drawn again only on a relayout,
// so stepping a big tree costs it nothing.
#pragma once

#include <QImage>
#include <QWidget>

namespace tp::ui {

class TreeCanvas;

class OverviewMap : public QWidget {
    Q_OBJECT
  public:
    explicit OverviewMap(TreeCanvas* canvas);

    void setEnabledByUser(bool on); // View ▸ Overview
    bool isEnabledByUser() const { return wanted_; }
    // The tree was laid out again, or the canvas moved or zoomed: redraw and show or hide.
    void treeChanged();
    void viewMoved();

    QRectF frameRect() const; // the canvas's visible part, in this widget's coordinates (for tests)
    QPointF toScene(QPointF local) const;

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

  private:
    void place();
    QRectF mapRect() const; // where the tree is drawn inside the widget
    void moveCanvasTo(QPointF local);

    TreeCanvas* canvas_;
    QImage image_;
    QRectF scene_; // the scene rect drawn into image_
    bool wanted_ = true;
};

} // namespace tp::ui
