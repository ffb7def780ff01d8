#include "canvas_legend.h"

#include "colors.h"
#include "node_item.h"
#include "overview_map.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QEnterEvent>
#include <QPainter>
#include <QScrollBar>

#include <algorithm>
#include <vector>

namespace tp::ui {
namespace {

constexpr int kMargin = 8; // from the viewport's edges, as the overview's

// The open legend's contents: two columns of swatches, the states (borders) and the kinds (fills).
class LegendPainter {
  public:
    explicit LegendPainter(const QFont& font) : font_(font) {}

    QSize size() const {
        const QFontMetrics fm(font_);
        auto widest = [&](const auto& rows) {
            int w = 0;
            for (const Row& r : rows) w = std::max(w, fm.horizontalAdvance(r.text));
            return w;
        };
        const int w =
            kPad + kSwatchW + kGap + widest(states()) + 3 * kGap + kSwatchW + kGap + widest(kinds()) + kPad;
        const int rows = static_cast<int>(std::max(states().size(), kinds().size())) + 1;
        return {w, 2 * kPad + rows * rowHeight(fm)};
    }

    void paint(QPainter& p, int width) const {
        const QFontMetrics fm(font_);
        int colA = kPad, colB = kPad;
        int w = 0;
        for (const Row& r : states()) w = std::max(w, fm.horizontalAdvance(r.text));
        colB = kPad + kSwatchW + kGap + w + 3 * kGap;
        drawColumn(p, fm, width, colA, CanvasLegend::tr("State (border)"), states());
        drawColumn(p, fm, width, colB, CanvasLegend::tr("Kind (fill)"), kinds());
    }

  private:
    static constexpr int kPad = 7, kGap = 6, kSwatchW = 22, kSwatchH = 11;
    enum class Swatch { Border, DimmedBorder, Fill, Frame };
    struct Row {
        Swatch swatch;
        QColor color;
        QString text;
    };

    static int rowHeight(const QFontMetrics& fm) { return std::max(fm.height(), kSwatchH) + 3; }

    static std::vector<Row> states() {
        return {{Swatch::Border, colors::state(State::Running), CanvasLegend::tr("R  running")},
                {Swatch::Border, colors::state(State::Success), CanvasLegend::tr("S  success")},
                {Swatch::Border, colors::state(State::Failure), CanvasLegend::tr("F  failure")},
                {Swatch::Border, colors::state(State::Undefined), CanvasLegend::tr("\u2205  not run yet")},
                {Swatch::DimmedBorder, colors::state(State::Success), CanvasLegend::tr("not ticked in this tick")}};
    }
    static std::vector<Row> kinds() {
        return {{Swatch::Fill, colors::actionFill(), CanvasLegend::tr("action")},
                {Swatch::Fill, colors::conditionFill(), CanvasLegend::tr("condition")},
                {Swatch::Fill, colors::controlFill(), CanvasLegend::tr("control  -> ? => =")},
                {Swatch::Fill, colors::templateFill(), CanvasLegend::tr("<template> hidden")},
                {Swatch::Fill, colors::viewChildFill(), CanvasLegend::tr("its child (expanded)")},
                {Swatch::Frame, colors::frameBorder(), CanvasLegend::tr("expanded template")}};
    }

    void drawColumn(QPainter& p, const QFontMetrics& fm, int width, int x, const QString& title,
                    const std::vector<Row>& rows) const {
        const int rh = rowHeight(fm);
        int y = kPad;
        QFont bold = font_;
        bold.setBold(true);
        p.setFont(bold);
        p.setPen(colors::text());
        p.drawText(QRect(x, y, width - x, rh), Qt::AlignLeft | Qt::AlignVCenter, title);
        p.setFont(font_);
        for (const Row& r : rows) {
            y += rh;
            const QRectF sw(x + 1.5, y + (rh - kSwatchH) / 2.0, kSwatchW - 3, kSwatchH);
            QPen pen(r.color, 2.5);
            QBrush brush(Qt::white);
            p.setOpacity(1.0);
            switch (r.swatch) {
            case Swatch::DimmedBorder:
                pen.setDashPattern({2.0, 1.5});
                p.setOpacity(colors::kDimmedOpacity);
                break;
            case Swatch::Fill:
                pen = QPen(QColor(120, 120, 120), 1);
                brush = r.color;
                break;
            case Swatch::Frame:
                pen = QPen(colors::frameBorder(), 1.5);
                brush = colors::frameFill();
                break;
            case Swatch::Border:
                break;
            }
            p.setPen(pen);
            p.setBrush(brush);
            p.drawRoundedRect(sw, 3, 3);
            p.setOpacity(1.0);
            p.setPen(colors::text());
            p.drawText(QRect(x + kSwatchW + kGap, y, width - x, rh), Qt::AlignLeft | Qt::AlignVCenter,
                       r.text);
        }
    }

    QFont font_;
};

} // namespace

CanvasLegend::CanvasLegend(TreeCanvas* canvas) : QWidget(canvas), canvas_(canvas) {
    // A child of the view, not of the viewport: the viewport scrolls its children along with the scene.
    setObjectName("canvasLegend");
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() > 0 ? f.pointSizeF() * 0.85 : 8);
    setFont(f);
    setToolTip(tr("What the colours mean (View \u25b8 Legend hides it)"));
    canvas_->viewport()->installEventFilter(this);
    canvas_->overview()->installEventFilter(this);
    connect(canvas_->horizontalScrollBar(), &QScrollBar::valueChanged, this, &CanvasLegend::place);
    connect(canvas_->verticalScrollBar(), &QScrollBar::valueChanged, this, &CanvasLegend::place);
    connect(canvas_, &TreeCanvas::zoomChanged, this, &CanvasLegend::place);
    connect(canvas_->treeScene(), &TreeScene::relayouted, this, &CanvasLegend::place);
    place();
}

QSize CanvasLegend::openSize() const {
    return LegendPainter(font()).size();
}

QSize CanvasLegend::foldedSize() const {
    const QFontMetrics fm(font());
    return {fm.horizontalAdvance(tr("Legend \u25b4")) + 16, fm.height() + 8};
}

QRect CanvasLegend::cornerRect(QSize size) const {
    const QRect vp = canvas_->viewport()->geometry();
    return {QPoint(vp.left() + kMargin, vp.bottom() - size.height() - kMargin + 1), size};
}

QRect CanvasLegend::tabRect() const {
    QRect r = cornerRect(foldedSize());
    // A canvas too narrow for the tab beside the overview: above it.
    const QWidget* overview = canvas_->overview();
    if (overview->isVisible() && r.adjusted(0, 0, kMargin, 0).intersects(overview->geometry()))
        r.moveBottom(overview->geometry().top() - kMargin);
    return r;
}

bool CanvasLegend::wouldHideSomething(QRect r) const {
    const QWidget* overview = canvas_->overview();
    if (overview->isVisible() && r.adjusted(-kMargin, 0, kMargin, 0).intersects(overview->geometry()))
        return true;
    // Any node's box under it (the scene's index finds them without a walk over every node).
    const QRect inViewport = r.translated(-canvas_->viewport()->pos());
    const QRectF area = canvas_->mapToScene(inViewport).boundingRect();
    for (const QGraphicsItem* item : canvas_->treeScene()->items(area, Qt::IntersectsItemBoundingRect))
        if (item->type() == NodeItem::Type) return true;
    return false;
}

void CanvasLegend::place() {
    const QRect open = cornerRect(openSize());
    const QRect tab = tabRect();
    const bool wasOpen = open_;
    open_ = peeking_ || !wouldHideSomething(open);
    // Open at rest, it lets the mouse through to the canvas (a drag on it pans); folded or peeked at, it
    // takes the mouse itself.
    setAttribute(Qt::WA_TransparentForMouseEvents, open_ && !peeking_);
    if (peeking_) // grown from the tab, which stays under the mouse
        setGeometry(QRect(QPoint(tab.left(), tab.bottom() - open.height() + 1), open.size()));
    else
        setGeometry(open_ ? open : tab);
    if (peeking_) raise(); // above the overview it may lie over; at rest they never meet
    if (wasOpen != open_) update();
}

bool CanvasLegend::eventFilter(QObject* watched, QEvent* e) {
    switch (e->type()) {
    case QEvent::Resize:
    case QEvent::Move:
    case QEvent::Show:
    case QEvent::Hide:
        if (watched == canvas_->viewport() || watched == canvas_->overview()) place();
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, e);
}

void CanvasLegend::enterEvent(QEnterEvent* e) {
    QWidget::enterEvent(e);
    if (!open_) {
        peeking_ = true;
        place();
    }
}

void CanvasLegend::leaveEvent(QEvent* e) {
    QWidget::leaveEvent(e);
    if (peeking_) {
        peeking_ = false;
        place();
    }
}

void CanvasLegend::mousePressEvent(QMouseEvent* e) {
    // Without hover (a touch screen, a pen) a click opens it; a click on it open folds it back.
    peeking_ = !peeking_;
    place();
    e->accept();
}

void CanvasLegend::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0, 0, 0, 60), 1));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5), 5, 5);
    if (open_) {
        LegendPainter(font()).paint(p, width());
        return;
    }
    p.setPen(colors::text());
    p.drawText(rect(), Qt::AlignCenter, tr("Legend \u25b4"));
}

} // namespace tp::ui
