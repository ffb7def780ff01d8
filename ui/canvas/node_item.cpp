#include "node_item.h"

#include "colors.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>

namespace tp::ui {
namespace {

constexpr double kDotSize = 8;
constexpr double kDotGap = 2, kCountGap = 6;
constexpr int kMaxDetailLines = 3;

QFont derived(const QFont& base, double scale, bool bold, bool italic) {
    QFont f = base;
    if (base.pointSizeF() > 0)
        f.setPointSizeF(base.pointSizeF() * scale);
    else
        f.setPixelSize(std::max(6, static_cast<int>(base.pixelSize() * scale)));
    f.setBold(bold);
    f.setItalic(italic);
    f.setKerning(false); // so that NodeFont::width is exact
    return f;
}

} // namespace

NodeFont::NodeFont(const QFont& f) : font(f), metrics(f) {
    for (int c = 32; c < 128; ++c) ascii[c] = metrics.horizontalAdvance(QChar(c));
}

double NodeFont::width(const QString& text) const {
    double w = 0;
    for (QChar c : text) {
        if (c.unicode() < 32 || c.unicode() >= 128) return metrics.horizontalAdvance(text);
        w += ascii[c.unicode()];
    }
    return w;
}

QString NodeFont::fit(const QString& text, Qt::TextElideMode mode, double maxWidth) const {
    return width(text) <= maxWidth ? text : metrics.elidedText(text, mode, maxWidth);
}

NodeStyle::NodeStyle(const QFont& base)
    : name(derived(base, 1.0, true, false)), detail(derived(base, 0.9, false, false)),
      templ(derived(base, 0.9, false, true)), namePen(colors::text()), detailPen(colors::detailText()),
      templatePen(colors::templateAccent().darker(130)), highlightPen(colors::selection(), 2.5),
      badgePen(Qt::white, 1.8), placeholderPen(colors::placeholderText(), 1.6, Qt::DashLine),
      placeholderTextPen(colors::placeholderText()),
      brokenPen(colors::state(State::Failure), 2.0, Qt::DashLine) {
    badgePen.setCapStyle(Qt::RoundCap);
    for (int i = 0; i < 8; ++i) {
        QPen& p = borderPens[i];
        p = QPen(colors::state(static_cast<State>(i / 2)), border);
        p.setJoinStyle(Qt::RoundJoin);
        if (i % 2) p.setDashPattern({2.0, 1.5});
    }
}

QStringList wrapParts(const QStringList& parts, const NodeFont& font, double width, int maxLines) {
    static const QString gap = QStringLiteral("  ");
    const double gapW = font.width(gap);
    QStringList lines;
    QString current;
    double currentW = 0;
    for (const QString& part : parts) {
        const double w = font.width(part);
        if (current.isEmpty() || currentW + gapW + w <= width) {
            currentW = current.isEmpty() ? w : currentW + gapW + w;
            current = current.isEmpty() ? part : current + gap + part;
            continue;
        }
        lines << current;
        current = part;
        currentW = w;
    }
    if (!current.isEmpty()) lines << current;
    if (lines.size() > maxLines) {
        // What does not fit is cut from the last line, which says so with its ellipsis.
        const QString rest = lines.mid(maxLines - 1).join(gap);
        lines = lines.mid(0, maxLines - 1);
        lines << rest + gap + QChar(0x2026);
    }
    for (QString& l : lines) l = font.fit(l, Qt::ElideRight, width);
    return lines;
}

bool NodeItem::Content::looksLike(const Content& o) const {
    return kind == o.kind && type == o.type && viewChild == o.viewChild && placeholder == o.placeholder &&
           collapsed == o.collapsed && broken == o.broken && hiddenCount == o.hiddenCount && name == o.name &&
           templateName == o.templateName && details == o.details;
}

NodeItem::NodeItem(const NodeStyle* style, Content content)
    : style_(style), pen_(style->borderPen(State::Undefined, false)) {
    setAcceptedMouseButtons(Qt::LeftButton | Qt::RightButton);
    // No item cache: measured, DeviceCoordinateCache doubles the cost of a fitted 2,000-node view (every
    // zoom step re-renders every pixmap) and gains nothing at 100 %.
    setContent(std::move(content));
}

void NodeItem::setContent(Content c) {
    if (c.looksLike(c_) && !lines_.empty()) {
        c_.viewIndex = c.viewIndex;
        c_.treeNode = c.treeNode;
        c_.instance = c.instance;
        return;
    }
    prepareGeometryChange();
    c_ = std::move(c);
    if (c_.kind == Kind::Instance)
        fill_ = colors::templateFill();
    else if (c_.type == NodeType::Action)
        fill_ = colors::actionFill();
    else if (c_.type == NodeType::Condition)
        fill_ = colors::conditionFill();
    else
        fill_ = colors::controlFill();
    if (c_.viewChild) fill_ = colors::viewChildFill();
    if (c_.placeholder) fill_ = colors::placeholderFill();
    if (c_.broken) fill_ = colors::brokenFill();
    lines_.clear();
    buildLines();
}

const NodeFont& NodeItem::font(LineStyle s) const {
    return s == LineStyle::Name ? style_->name : (s == LineStyle::Template ? style_->templ : style_->detail);
}

void NodeItem::buildLines() {
    const NodeStyle& st = *style_;
    const double maxW = st.maxTextWidth;
    if (c_.placeholder) {
        // What the instance passes goes here: its name and what it is, not the stand-in's fields.
        lines_.push_back({st.name.fit(c_.name, Qt::ElideMiddle, maxW), LineStyle::Name, {}});
        lines_.push_back({QStringLiteral("(argument)"), LineStyle::Detail, {}});
    } else if (c_.kind == Kind::Instance) {
        const QString t = QLatin1Char('<') + c_.templateName + QLatin1Char('>');
        lines_.push_back({st.templ.fit(t, Qt::ElideRight, maxW), LineStyle::Template, {}});
        lines_.push_back({st.name.fit(c_.name, Qt::ElideMiddle, maxW), LineStyle::Name, {}});
    } else {
        const QString sym = QString::fromUtf8(nodeTypeSymbol(c_.type).data(),
                                              static_cast<int>(nodeTypeSymbol(c_.type).size()));
        const QString head = sym.isEmpty() ? c_.name : sym + QStringLiteral("  ") + c_.name;
        lines_.push_back({st.name.fit(head, Qt::ElideMiddle, maxW), LineStyle::Name, {}});
    }
    if (!c_.placeholder)
        for (const QString& l : wrapParts(c_.details, st.detail, maxW, kMaxDetailLines))
            lines_.push_back({l, LineStyle::Detail, {}});

    // Width: the widest line; the first line of a templated node keeps clear of the badge on both sides,
    // so it stays centred.
    double w = 0;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
        double lw = font(lines_[i].style).width(lines_[i].text);
        if (i == 0 && c_.kind == Kind::Instance) lw += 2 * (st.badgeSize + 4);
        w = std::max(w, lw);
    }
    if (c_.collapsed) {
        // Room for the worst case: every state present with as many digits as the total.
        const QString digits(QString::number(c_.hiddenCount).size(), QLatin1Char('8'));
        const double countW = st.detail.width(QStringLiteral("+") + digits) +
                              4 * (kCountGap + kDotSize + kDotGap + st.detail.width(digits));
        w = std::max(w, countW);
    }
    w = std::max(w + 2 * st.padX, st.minWidth);

    double h = 2 * st.padY;
    for (const Line& l : lines_) h += font(l.style).metrics.height() + st.lineGap;
    if (c_.collapsed) h += st.detail.metrics.height() + st.lineGap;
    h -= st.lineGap;
    rect_ = QRectF(-w / 2, -h / 2, w, h);

    double y = rect_.top() + st.padY;
    for (Line& l : lines_) {
        const NodeFont& f = font(l.style);
        l.baseline = QPointF(-f.width(l.text) / 2, y + f.metrics.ascent());
        y += f.metrics.height() + st.lineGap;
    }
    countsBaseline_ = y + st.detail.metrics.ascent();
    updateCountsText();
}

QStringList NodeItem::label() const {
    QStringList out;
    for (const Line& l : lines_) out << l.text;
    if (c_.collapsed) {
        QString counts = countsText_;
        for (int s = 0; s < 4; ++s)
            if (!countTexts_[s].isEmpty())
                counts +=
                    QStringLiteral(" ") + QLatin1Char(stateLetter(static_cast<State>(s))) + countTexts_[s];
        out << counts;
    }
    return out;
}

QRectF NodeItem::boundingRect() const {
    const double m = style_->border / 2 + style_->highlightGap + 2;
    return rect_.adjusted(-m, -m, m, m);
}

QRectF NodeItem::badgeRect() const {
    if (c_.kind != Kind::Instance) return {};
    const double s = style_->badgeSize;
    return QRectF(rect_.right() - style_->padX / 2 - s, rect_.top() + style_->padY, s, s);
}

bool NodeItem::setState(State s, bool dimmed, bool repaint) {
    if (s == state_ && dimmed == dimmed_) return false;
    state_ = s;
    dimmed_ = dimmed;
    pen_ = style_->borderPen(s, dimmed);
    if (repaint) update();
    return true;
}

void NodeItem::setHiddenStates(const std::array<int, 4>& counts) {
    if (counts == hiddenStates_) return;
    hiddenStates_ = counts;
    updateCountsText();
    update();
}

void NodeItem::updateCountsText() {
    if (!c_.collapsed) return;
    countsText_ = QStringLiteral("+") + QString::number(c_.hiddenCount);
    for (int s = 0; s < 4; ++s)
        countTexts_[s] = hiddenStates_[s] ? QString::number(hiddenStates_[s]) : QString();
}

void NodeItem::setHighlighted(bool on) {
    if (on == highlighted_) return;
    highlighted_ = on;
    update();
}

void NodeItem::paint(QPainter* p, const QStyleOptionGraphicsItem* option, QWidget*) {
    const NodeStyle& st = *style_;
    const double lod = option->levelOfDetailFromTransform(p->worldTransform());
    if (dimmed_) p->setOpacity(colors::kDimmedOpacity);
    p->setPen(c_.placeholder ? st.placeholderPen : c_.broken ? st.brokenPen : pen_);
    p->setBrush(fill_);
    // Tiny boxes: no antialiasing, no rounding, no text (the view restores nothing: every item sets it).
    p->setRenderHint(QPainter::Antialiasing, lod >= kTextLod);
    if (lod < kTextLod) {
        // A 3 px border would be a fraction of a pixel: the state fills the box, so the overview shows it.
        p->setPen(Qt::NoPen);
        p->setBrush(colors::state(state_));
        p->drawRect(rect_);
    } else {
        p->drawRoundedRect(rect_, st.radius, st.radius);
        // Text stays more legible than the box when dimmed.
        if (dimmed_) p->setOpacity(0.7);
        for (const Line& l : lines_) {
            p->setFont(font(l.style).font);
            p->setPen(c_.placeholder                 ? st.placeholderTextPen
                      : l.style == LineStyle::Name   ? st.namePen
                      : l.style == LineStyle::Detail ? st.detailPen
                                                     : st.templatePen);
            p->drawText(l.baseline, l.text);
        }
        if (c_.kind == Kind::Instance) paintBadge(p);
        if (c_.broken) paintErrorBadge(p);
        if (c_.collapsed) paintCounts(p);
    }
    if (highlighted_) {
        p->setOpacity(1.0);
        p->setPen(st.highlightPen);
        p->setBrush(Qt::NoBrush);
        const double m = st.border / 2 + st.highlightGap / 2 + 1;
        p->drawRoundedRect(rect_.adjusted(-m, -m, m, m), st.radius + m, st.radius + m);
    }
}

void NodeItem::paintBadge(QPainter* p) const {
    const QRectF b = badgeRect();
    p->setPen(Qt::NoPen);
    p->setBrush(colors::templateAccent());
    p->drawRoundedRect(b, 3, 3);
    p->setPen(style_->badgePen);
    const QPointF c = b.center();
    const double a = b.width() * 0.28;
    p->drawLine(QPointF(c.x() - a, c.y()), QPointF(c.x() + a, c.y()));
    p->drawLine(QPointF(c.x(), c.y() - a), QPointF(c.x(), c.y() + a));
}

// A red disc with "!" on the top left corner: this child is in the file, but could not be made.
void NodeItem::paintErrorBadge(QPainter* p) const {
    const double d = style_->detail.metrics.height() * 1.1;
    const QRectF b(rect_.left() - d / 3, rect_.top() - d / 3, d, d);
    p->setPen(Qt::NoPen);
    p->setBrush(colors::state(State::Failure));
    p->drawEllipse(b);
    QFont f = style_->name.font;
    f.setBold(true);
    p->setFont(f);
    p->setPen(Qt::white);
    p->drawText(b, Qt::AlignCenter, QStringLiteral("!"));
}

// "+16  ● 1  ● 15": how many nodes the collapsed node hides, and how many are in each state.
void NodeItem::paintCounts(QPainter* p) const {
    const NodeFont& f = style_->detail;
    const QFontMetricsF& fm = f.metrics;
    double w = f.width(countsText_);
    for (int s = 0; s < 4; ++s)
        if (!countTexts_[s].isEmpty()) w += kCountGap + kDotSize + kDotGap + f.width(countTexts_[s]);
    double x = -w / 2;
    p->setFont(f.font);
    p->setPen(style_->namePen);
    p->drawText(QPointF(x, countsBaseline_), countsText_);
    x += f.width(countsText_);
    const double dotY = countsBaseline_ - fm.ascent() / 2 - kDotSize / 2 + fm.descent() / 2;
    for (int s = 0; s < 4; ++s) {
        if (countTexts_[s].isEmpty()) continue;
        x += kCountGap;
        p->setPen(Qt::NoPen);
        p->setBrush(colors::state(static_cast<State>(s)));
        p->drawEllipse(QRectF(x, dotY, kDotSize, kDotSize));
        x += kDotSize + kDotGap;
        p->setPen(style_->detailPen);
        p->drawText(QPointF(x, countsBaseline_), countTexts_[s]);
        x += f.width(countTexts_[s]);
    }
}

} // namespace tp::ui
