// The debugger's timeline: a horizontal slider over the recorded ticks where a click on the groove goes to
// the tick under the cursor (a plain QSlider pages towards it instead) and the handle then follows a drag.
#pragma once

#include <QSlider>

namespace tp::ui {

class TimelineSlider : public QSlider {
    Q_OBJECT
  public:
    explicit TimelineSlider(QWidget* parent = nullptr);

    // The value whose handle would be centred at `pos` (widget coordinates).
    int valueAt(QPoint pos) const;

  protected:
    void mousePressEvent(QMouseEvent* event) override;
};

} // namespace tp::ui
