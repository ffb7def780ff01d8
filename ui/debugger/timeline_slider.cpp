#include "timeline_slider.h"

#include <QMouseEvent>
#include <QStyle>
#include <QStyleOptionSlider>

namespace tp::ui {

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {}

int TimelineSlider::valueAt(QPoint pos) const {
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    const QRect groove = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
    const QRect handle = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
    // As QSlider maps a drag: the handle's left edge runs from the groove's left to its right less a handle.
    const int span = groove.width() - handle.width();
    const int x = pos.x() - handle.width() / 2 - groove.x();
    return QStyle::sliderValueFromPosition(minimum(), maximum(), x, span, opt.upsideDown);
}

void TimelineSlider::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton && isEnabled() && maximum() > minimum()) {
        QStyleOptionSlider opt;
        initStyleOption(&opt);
        const QPoint p = e->position().toPoint();
        if (style()->hitTestComplexControl(QStyle::CC_Slider, &opt, p, this) != QStyle::SC_SliderHandle) {
            setValue(valueAt(p));
            // The handle is under the cursor now: the press below grabs it, so that a drag goes on from
            // here. Where it is not (the far ends), the press must not page on.
            initStyleOption(&opt);
            if (style()->hitTestComplexControl(QStyle::CC_Slider, &opt, p, this) != QStyle::SC_SliderHandle) {
                e->accept();
                return;
            }
        }
    }
    QSlider::mousePressEvent(e);
}

} // namespace tp::ui
