#include "memory_name_delegate.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QStyle>

#include <algorithm>

namespace tp::ui {

QString elideName(const QString& name, const QFontMetrics& fm, int width) {
    if (fm.horizontalAdvance(name) <= width) return name;
    const QString ellipsis(QChar(0x2026));
    qsizetype head = 0;
    while (head < name.size() && name[head] == u'_') ++head;
    head = std::min(name.size(), head + 2);
    const QString start = name.left(head) + ellipsis;
    const int room = width - fm.horizontalAdvance(start);
    // Too narrow for the start and a few letters of the end: the end alone.
    if (room < fm.horizontalAdvance(name.right(4))) return fm.elidedText(name, Qt::ElideLeft, width);
    qsizetype tail = 4;
    while (head + tail < name.size() && fm.horizontalAdvance(name.right(tail + 1)) <= room) ++tail;
    return start + name.right(tail);
}

MemoryNameDelegate::MemoryNameDelegate(QAbstractItemView* view) : QStyledItemDelegate(view), view_(view) {}

void MemoryNameDelegate::initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const {
    QStyledItemDelegate::initStyleOption(option, index);
    if (!(option->features & QStyleOptionViewItem::HasDisplay)) return;
    const QWidget* widget = option->widget;
    const QStyle* style = widget ? widget->style() : QApplication::style();
    // The room the style gives the text: the cell less the icon, less its text margins.
    const QRect text = style->subElementRect(QStyle::SE_ItemViewItemText, option, widget);
    const int margin = style->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, widget) + 1;
    option->text = elideName(option->text, QFontMetrics(option->font), text.width() - 2 * margin);
}

QString MemoryNameDelegate::shownText(const QModelIndex& index) const {
    QStyleOptionViewItem opt;
    opt.initFrom(view_->viewport());
    opt.widget = view_;
    opt.rect = view_->visualRect(index);
    const int icon = view_->style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, view_);
    opt.decorationSize = view_->iconSize().isValid() ? view_->iconSize() : QSize(icon, icon);
    opt.textElideMode = view_->textElideMode();
    initStyleOption(&opt, index);
    return opt.text;
}

} // namespace tp::ui
