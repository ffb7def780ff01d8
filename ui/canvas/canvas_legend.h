// The legend of the canvas's colours (node states as borders, node kinds as fills) in its bottom left
// corner. It stays out of the tree's way: open where it covers no node and keeps clear of the overview
// (bottom right), otherwise folded into a small "Legend" tab that opens while the mouse is on it (hover or
// click; opened so in a canvas narrower than both, it may lie over the overview until the mouse leaves).
// It looks again whenever the view moves or zooms, the tree is laid out, or the overview comes or goes.
// View ▸ Legend hides it altogether (TreeCanvas::setLegendVisible).
#pragma once

#include <QWidget>

namespace tp::ui {

class TreeCanvas;

class CanvasLegend : public QWidget {
    Q_OBJECT
  public:
    explicit CanvasLegend(TreeCanvas* canvas);

    bool isOpen() const { return open_; }
    QSize openSize() const; // the whole legend's size
    QSize foldedSize() const;
    // Opens or folds as what is under it asks, and moves to the corner.
    void place();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void paintEvent(QPaintEvent* event) override;

  private:
    QRect cornerRect(QSize size) const; // in the canvas's coordinates
    QRect tabRect() const;              // the folded tab's place, clear of the overview
    bool wouldHideSomething(QRect r) const;

    TreeCanvas* canvas_;
    bool open_ = true;
    bool peeking_ = false; // the mouse is on it: open whatever it covers
};

} // namespace tp::ui
