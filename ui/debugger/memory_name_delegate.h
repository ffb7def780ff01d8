// How the Memory panel draws a variable's name when its column is too narrow: the start (the leading
// underscores and a few letters) and as much of the end as fits, "__mi…latch_0_mem". Generated names share
// long middles (a templated node's path), and what tells two apart is mostly at their end; eliding in the
// middle made `__mission_latch_0_mem` and `__mission_latch_1_mem` both read `__mi…mem`. The tooltip has the
// whole name (MemoryModel).
#pragma once

#include <QStyledItemDelegate>

class QAbstractItemView;

namespace tp::ui {

// `name` as it fits in `width` pixels of `fm`'s font.
QString elideName(const QString& name, const QFontMetrics& fm, int width);

class MemoryNameDelegate : public QStyledItemDelegate {
    Q_OBJECT
  public:
    explicit MemoryNameDelegate(QAbstractItemView* view);

    // The text drawn for `index` of the view at its present column width (for tests).
    QString shownText(const QModelIndex& index) const;

  protected:
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override;

  private:
    QAbstractItemView* view_;
};

} // namespace tp::ui
