#include "yaml_editor.h"

#include "colors.h"
#include "line_diff.h"
#include "yaml_highlighter.h"

#include <QApplication>
#include <QFontDatabase>
#include <QHelpEvent>
#include <QLabel>
#include <QPainter>
#include <QRegularExpression>
#include <QScopedValueRollback>
#include <QScrollBar>
#include <QTextBlock>
#include <QTimer>
#include <QToolTip>

#include <algorithm>

namespace tp::ui {

namespace {

QColor currentLineColor() {
    return {255, 249, 219};
}
QColor highlightColor() {
    QColor c = colors::selection();
    c.setAlpha(40);
    return c;
}
QColor errorColor() {
    return {225, 30, 30};
}
QColor warningColor() {
    return {235, 140, 0};
}

// The window's Undo/Redo actions own these keys; the editor has no undo of its own.
bool isUndoRedo(const QKeyEvent* e) {
    if (e->matches(QKeySequence::Undo) || e->matches(QKeySequence::Redo)) return true;
    const auto mods = e->modifiers() & ~Qt::KeypadModifier;
    return (e->key() == Qt::Key_Z &&
            (mods == Qt::ControlModifier || mods == (Qt::ControlModifier | Qt::ShiftModifier))) ||
           (e->key() == Qt::Key_Y && mods == Qt::ControlModifier);
}

// How far a diagnostic of length 0 reaches from `start`: a quoted scalar, a word (names, numbers,
// `$arg`, `t/latch`, `__STATE__x`), a run of operator characters, or one character.
int tokenLength(const QString& line, int start) {
    const int n = static_cast<int>(line.size());
    if (start >= n) return 0;
    const QChar first = line[start];
    if (first == u'"' || first == u'\'') {
        for (int i = start + 1; i < n; ++i) {
            if (first == u'"' && line[i] == u'\\')
                ++i;
            else if (line[i] == first)
                return i + 1 - start;
        }
        return n - start;
    }
    auto kind = [](QChar c) {
        if (c.isSpace()) return 0;
        if (c.isLetterOrNumber() || c == u'_' || c == u'$' || c == u'~' || c == u'.' || c == u'/') return 1;
        if (QStringView(u",[]{}:#\"'").contains(c)) return 2;
        return 3;
    };
    const int k = kind(first);
    if (k == 0 || k == 2) return 1;
    int end = start + 1;
    while (end < n && kind(line[end]) == k) ++end;
    return end - start;
}

} // namespace

// The line numbers, left of the viewport; painted by the editor, which knows the block geometry.
class YamlEditor::Gutter : public QWidget {
  public:
    explicit Gutter(YamlEditor* editor) : QWidget(editor), editor_(editor) {
        setObjectName(QStringLiteral("yamlGutter"));
    }

  protected:
    void paintEvent(QPaintEvent* event) override { editor_->paintGutter(event); }
    bool event(QEvent* event) override {
        if (event->type() == QEvent::ToolTip) {
            auto* help = static_cast<QHelpEvent*>(event);
            const QString text = editor_->gutterToolTip(help->pos().y());
            if (text.isEmpty())
                QToolTip::hideText();
            else
                QToolTip::showText(help->globalPos(), text, this);
            return true;
        }
        return QWidget::event(event);
    }

  private:
    YamlEditor* editor_;
};

YamlEditor::YamlEditor(QWidget* parent)
    : QPlainTextEdit(parent), gutter_(new Gutter(this)), banner_(new QLabel(this)),
      pauseTimer_(new QTimer(this)) {
    setObjectName(QStringLiteral("yamlEditor"));
    setUndoRedoEnabled(false);
    setLineWrapMode(NoWrap);
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setTabStopDistance(fontMetrics().horizontalAdvance(u' ') * 2);
    highlighter_ = new YamlHighlighter(document());

    banner_->setObjectName(QStringLiteral("yamlBanner"));
    banner_->setFont(QApplication::font(banner_)); // the UI's font, not the editor's monospace
    banner_->setWordWrap(true);
    banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    banner_->setStyleSheet(QStringLiteral("QLabel { background: #fff3cd; color: #664d03; border-bottom: 1px "
                                          "solid #e8d18a; padding: 3px 6px; }"));
    banner_->hide();

    pauseTimer_->setSingleShot(true);
    pauseTimer_->setInterval(pauseMs_);
    connect(pauseTimer_, &QTimer::timeout, this, &YamlEditor::editingPaused);
    connect(this, &QPlainTextEdit::textChanged, this, &YamlEditor::onTextChanged);
    connect(this, &QPlainTextEdit::cursorPositionChanged, this, &YamlEditor::onCursorMoved);
    connect(this, &QPlainTextEdit::blockCountChanged, this, &YamlEditor::layoutChrome);
    connect(this, &QPlainTextEdit::updateRequest, this, [this](const QRect& rect, int dy) {
        if (dy != 0)
            gutter_->scroll(0, dy);
        else
            gutter_->update(0, rect.y(), gutter_->width(), rect.height());
    });
    layoutChrome();
    updateExtraSelections();
}

// --- text ------------------------------------------------------------------------------------------

void YamlEditor::setTextKeepingView(const QString& newText) {
    QString text = newText;
    text.replace(QLatin1String("\r\n"), QLatin1String("\n")).replace(u'\r', u'\n');
    const QScopedValueRollback guard(programmatic_, programmatic_ + 1);

    const QTextCursor was = textCursor();
    const QTextBlock anchorBlock = document()->findBlock(was.anchor());
    const int anchorLine = anchorBlock.blockNumber(), anchorColumn = was.anchor() - anchorBlock.position();
    const int line = was.blockNumber(), column = was.positionInBlock();
    const int vertical = verticalScrollBar()->value(), horizontal = horizontalScrollBar()->value();

    // Replace only the lines that differ: the unchanged blocks keep their layout and highlighting.
    const QString old = toPlainText();
    if (old != text) replaceChangedLines(old, text);

    auto positionOf = [this](int blockNumber, int col) {
        const QTextBlock b = document()->findBlockByNumber(std::min(blockNumber, blockCount() - 1));
        return b.position() + std::clamp(col, 0, b.length() - 1);
    };
    QTextCursor restored(document());
    restored.setPosition(positionOf(anchorLine, anchorColumn));
    restored.setPosition(positionOf(line, column), QTextCursor::KeepAnchor);
    setTextCursor(restored);
    verticalScrollBar()->setValue(vertical);
    horizontalScrollBar()->setValue(horizontal);
    if (lastLine_ != 0) lastLine_ = restored.blockNumber() + 1;

    placeDiagnostics();
    placeHighlight();
    updateExtraSelections();
}

void YamlEditor::replaceChangedLines(const QString& old, const QString& text) {
    const QList<QStringView> a = QStringView(old).split(u'\n'), b = QStringView(text).split(u'\n');
    // Where each old line starts (line i ends at starts[i + 1] - 1, its newline).
    std::vector<qsizetype> starts{0};
    for (const QStringView& l : a) starts.push_back(starts.back() + l.size() + 1);
    const auto hunks = diffLines(
        static_cast<int>(a.size()), static_cast<int>(b.size()), [&](int i, int j) { return a[i] == b[j]; },
        kMaxDiffLines);
    QTextCursor edit(document());
    edit.beginEditBlock();
    if (!hunks) {
        // Too much differs for a line diff: the middle between the common ends, as one replacement.
        const qsizetype common = std::min(old.size(), text.size());
        qsizetype prefix = 0;
        while (prefix < common && old[prefix] == text[prefix]) ++prefix;
        qsizetype suffix = 0;
        while (suffix < common - prefix && old[old.size() - 1 - suffix] == text[text.size() - 1 - suffix])
            ++suffix;
        edit.setPosition(static_cast<int>(prefix));
        edit.setPosition(static_cast<int>(old.size() - suffix), QTextCursor::KeepAnchor);
        edit.insertText(text.mid(prefix, text.size() - suffix - prefix));
    } else {
        // Last to first, so that the positions of the earlier ones stay true. Lines after a hunk are the
        // same in both texts, so a hunk reaches the old end exactly when it reaches the new one.
        for (auto h = hunks->rbegin(); h != hunks->rend(); ++h) {
            QString lines;
            qsizetype from = starts[h->aBegin], to = starts[h->aEnd];
            if (h->aEnd < a.size()) {
                for (int j = h->bBegin; j < h->bEnd; ++j) {
                    lines += b[j];
                    lines += u'\n';
                }
            } else if (h->aBegin > 0) {
                // At the end there is no newline after the last line: take the one before the first.
                from = starts[h->aBegin] - 1;
                to = old.size();
                for (int j = h->bBegin; j < h->bEnd; ++j) {
                    lines += u'\n';
                    lines += b[j];
                }
            } else {
                to = old.size();
                for (int j = h->bBegin; j < h->bEnd; ++j) {
                    if (j > h->bBegin) lines += u'\n';
                    lines += b[j];
                }
            }
            edit.setPosition(static_cast<int>(from));
            edit.setPosition(static_cast<int>(to), QTextCursor::KeepAnchor);
            edit.insertText(lines);
        }
    }
    edit.endEditBlock();
}

void YamlEditor::setPauseMs(int ms) {
    pauseMs_ = std::max(0, ms);
    pauseTimer_->setInterval(pauseMs_);
}

void YamlEditor::onTextChanged() {
    markersDirty_ = true;
    if (isProgrammatic()) return;
    emit textEdited();
    pauseTimer_->start();
}

void YamlEditor::onCursorMoved() {
    updateExtraSelections();
    gutter_->update(); // the current line's number is drawn darker
    if (isProgrammatic()) return;
    const QTextCursor c = textCursor();
    const int line = c.blockNumber() + 1;
    if (line == lastLine_) return;
    lastLine_ = line;
    emit cursorLineChanged(line, c.positionInBlock() + 1);
}

void YamlEditor::goTo(int line, int column) {
    const QTextBlock b = document()->findBlockByNumber(std::clamp(line, 1, blockCount()) - 1);
    QTextCursor c(b);
    c.setPosition(b.position() + std::clamp(column - 1, 0, b.length() - 1));
    setTextCursor(c);
    centerCursor();
    setFocus(Qt::OtherFocusReason);
}

// --- keys ------------------------------------------------------------------------------------------

bool YamlEditor::event(QEvent* event) {
    // QPlainTextEdit claims Undo/Redo as shortcut overrides even with its undo off; leaving them
    // unaccepted lets the window's QActions (the QUndoStack) have them.
    if (event->type() == QEvent::ShortcutOverride && isUndoRedo(static_cast<QKeyEvent*>(event))) {
        event->ignore();
        return false;
    }
    return QPlainTextEdit::event(event);
}

void YamlEditor::keyPressEvent(QKeyEvent* e) {
    if (isUndoRedo(e)) { // no window action took it: pass it on rather than swallow it
        e->ignore();
        return;
    }
    if (!isReadOnly()) {
        const auto mods = e->modifiers() & ~Qt::KeypadModifier;
        const int key = e->key();
        // Shift+Enter too: QPlainTextEdit would insert U+2028, which YAML does not read as a line end.
        if ((key == Qt::Key_Return || key == Qt::Key_Enter) &&
            (mods == Qt::NoModifier || mods == Qt::ShiftModifier)) {
            insertNewline();
            return;
        }
        if (key == Qt::Key_Tab && mods == Qt::NoModifier) {
            const QTextCursor c = textCursor();
            if (c.hasSelection() &&
                document()->findBlock(c.selectionStart()) != document()->findBlock(c.selectionEnd())) {
                indentLines(false);
            } else {
                QTextCursor t = textCursor();
                t.insertText(QStringLiteral("  "));
                setTextCursor(t);
            }
            return;
        }
        if (key == Qt::Key_Backtab || (key == Qt::Key_Tab && mods == Qt::ShiftModifier)) {
            indentLines(true);
            return;
        }
        if (key == Qt::Key_Backspace && mods == Qt::NoModifier && !textCursor().hasSelection()) {
            // In the indentation, back to the previous two-space stop.
            QTextCursor c = textCursor();
            const QString before = c.block().text().left(c.positionInBlock());
            if (!before.isEmpty() && before.count(u' ') == before.size()) {
                c.movePosition(QTextCursor::Left, QTextCursor::KeepAnchor, before.size() % 2 ? 1 : 2);
                c.removeSelectedText();
                setTextCursor(c);
                return;
            }
        }
    }
    QPlainTextEdit::keyPressEvent(e);
}

// Keeps the indentation; after `key:` (or `key: |`) indents two more than the key, past any `- `.
void YamlEditor::insertNewline() {
    QTextCursor c = textCursor();
    const QString before = c.block().text().left(c.selectionStart() - c.block().position());
    int lead = 0;
    while (lead < before.size() && before[lead] == u' ') ++lead;
    QString code = before;
    if (const int hash = YamlHighlighter::commentStart(code); hash >= 0) code.truncate(hash);
    while (!code.isEmpty() && code.back().isSpace()) code.chop(1);
    static const QRegularExpression opensBlock(QStringLiteral("(?::|:\\s+[|>][-+0-9]*)$"));
    int indent = lead;
    if (opensBlock.match(code).hasMatch()) {
        while (before.mid(indent, 2) == QLatin1String("- ")) {
            indent += 2;
            while (indent < before.size() && before[indent] == u' ') ++indent;
        }
        indent += 2;
    }
    c.beginEditBlock();
    c.insertText(u'\n' + QString(indent, u' '));
    c.endEditBlock();
    setTextCursor(c);
    ensureCursorVisible();
}

// Tab / Shift+Tab on the lines of the selection (or the cursor's line): two spaces in or out.
void YamlEditor::indentLines(bool out) {
    QTextCursor c = textCursor();
    QTextBlock block = document()->findBlock(c.selectionStart());
    QTextBlock last = document()->findBlock(c.selectionEnd());
    // A selection ending at the start of a line does not take that line along.
    if (c.hasSelection() && last != block && c.selectionEnd() == last.position()) last = last.previous();
    QTextCursor edit(document());
    edit.beginEditBlock();
    for (;; block = block.next()) {
        const QString t = block.text();
        edit.setPosition(block.position());
        if (out) {
            const int spaces = t.startsWith(QLatin1String("  ")) ? 2 : t.startsWith(u' ') ? 1 : 0;
            edit.setPosition(block.position() + spaces, QTextCursor::KeepAnchor);
            edit.removeSelectedText();
        } else if (!t.trimmed().isEmpty()) {
            edit.insertText(QStringLiteral("  "));
        }
        if (block == last) break;
    }
    edit.endEditBlock();
}

// --- diagnostics and highlighted lines --------------------------------------------------------------

void YamlEditor::setDiagnostics(const QList<EditorDiagnostic>& diagnostics) {
    diagnostics_ = diagnostics;
    placeDiagnostics();
    updateExtraSelections();
}

void YamlEditor::placeDiagnostics() {
    placed_.clear();
    diagnosticSelections_.clear();
    for (const EditorDiagnostic& d : diagnostics_) {
        if (d.line < 1 || d.line > blockCount()) continue;
        const QTextBlock b = document()->findBlockByNumber(d.line - 1);
        const QString t = b.text();
        const int n = static_cast<int>(t.size());
        int start = d.column - 1;
        if (d.column <= 0) { // no column: the line's first token
            start = 0;
            while (start < n && t[start].isSpace()) ++start;
        }
        start = std::clamp(start, 0, n);
        int length = d.length > 0 ? d.length : tokenLength(t, start);
        if (start == n && n > 0) { // past the end ("unexpected end of line"): the last character
            start = n - 1;
            length = 1;
        }
        length = std::min(length, n - start);
        QTextCursor range(document());
        range.setPosition(b.position() + start);
        range.setPosition(b.position() + start + length, QTextCursor::KeepAnchor);
        placed_.append({range, d.error, d.message});
    }
    // Warnings first: where both underline the same text, the error is drawn last, on top.
    for (bool errors : {false, true})
        for (const Placed& p : std::as_const(placed_)) {
            if (p.error != errors || !p.range.hasSelection()) continue;
            QTextEdit::ExtraSelection sel;
            sel.cursor = p.range;
            sel.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
            sel.format.setUnderlineColor(p.error ? errorColor() : warningColor());
            // A faint tint as well: a thin wave alone is easy to miss at small font sizes.
            QColor tint = p.error ? errorColor() : warningColor();
            tint.setAlpha(28);
            sel.format.setBackground(tint);
            diagnosticSelections_.append(sel);
        }
    markersDirty_ = true;
    gutter_->update();
}

QString YamlEditor::diagnosticAt(QPoint viewportPos) const {
    const int block = cursorForPosition(viewportPos).blockNumber();
    QStringList out;
    for (const Placed& p : placed_) {
        if (!p.range.hasSelection()) continue;
        QTextCursor from(p.range), to(p.range);
        from.setPosition(p.range.selectionStart());
        to.setPosition(p.range.selectionEnd());
        if (from.blockNumber() > block || to.blockNumber() < block) continue;
        const QRect a = cursorRect(from), b = cursorRect(to);
        // One line (the usual case): exactly the underlined characters; an edit may have split it.
        const QRect r = a.top() == b.top()
                            ? QRect(a.topLeft(), QPoint(b.left(), a.bottom()))
                            : QRect(QPoint(0, a.top()), QPoint(viewport()->width(), b.bottom()));
        if (r.contains(viewportPos) && !out.contains(p.message)) out << p.message;
    }
    return out.join(u'\n');
}

QString YamlEditor::diagnosticsOnLine(int line) const {
    QStringList out;
    for (const Placed& p : placed_) {
        QTextCursor from(p.range);
        from.setPosition(p.range.selectionStart());
        if (from.blockNumber() + 1 == line && !out.contains(p.message)) out << p.message;
    }
    return out.join(u'\n');
}

const QHash<int, bool>& YamlEditor::markerLines() const {
    if (markersDirty_) {
        markerLines_.clear();
        for (const Placed& p : placed_) {
            QTextCursor from(p.range);
            from.setPosition(p.range.selectionStart());
            bool& error = markerLines_[from.blockNumber()];
            error = error || p.error;
        }
        markersDirty_ = false;
    }
    return markerLines_;
}

void YamlEditor::highlightLines(int first, int last) {
    if (first <= 0 || last < first) {
        first = last = 0;
    } else {
        first = std::min(first, blockCount());
        last = std::clamp(last, first, blockCount());
    }
    highlightFirst_ = first;
    highlightLast_ = last;
    lastLine_ = 0;
    placeHighlight();
    updateExtraSelections();
    gutter_->update();
    if (first == 0) return;

    // Scroll only when some of it is out of view: centred when it fits, else from its first line.
    QScrollBar* bar = verticalScrollBar();
    const int lineHeight = std::max(1, qRound(blockBoundingRect(document()->firstBlock()).height()));
    const int visible = std::max(1, viewport()->height() / lineHeight);
    const int top = bar->value(), span = last - first + 1;
    if (first - 1 < top || last - 1 >= top + visible)
        bar->setValue(span <= visible ? first - 1 - (visible - span) / 2 : first - 2);
    // The declaration's start in view horizontally too.
    const QTextBlock b = document()->findBlockByNumber(first - 1);
    const int indent = static_cast<int>(b.text().size() - b.text().trimmed().size());
    QTextCursor start(b);
    start.setPosition(b.position() + std::min(indent, b.length() - 1));
    const QRect r = cursorRect(start);
    if (r.left() < 0 || r.left() > viewport()->width() - 2 * lineHeight) horizontalScrollBar()->setValue(0);
}

void YamlEditor::placeHighlight() {
    highlightSelections_.clear();
    if (highlightFirst_ == 0) return;
    // One full-width selection per line: the form QPlainTextEdit paints the whole width for.
    QTextBlock b = document()->findBlockByNumber(highlightFirst_ - 1);
    for (int line = highlightFirst_; line <= highlightLast_ && b.isValid(); ++line, b = b.next()) {
        QTextEdit::ExtraSelection sel;
        sel.cursor = QTextCursor(b);
        sel.format.setBackground(highlightColor());
        sel.format.setProperty(QTextFormat::FullWidthSelection, true);
        highlightSelections_.append(sel);
    }
}

void YamlEditor::updateExtraSelections() {
    QList<QTextEdit::ExtraSelection> all;
    all.reserve(1 + highlightSelections_.size() + diagnosticSelections_.size());
    QTextEdit::ExtraSelection current;
    current.cursor = textCursor();
    current.cursor.clearSelection();
    current.format.setBackground(currentLineColor());
    current.format.setProperty(QTextFormat::FullWidthSelection, true);
    all.append(current);
    // In this order: the node's tint is translucent over the current line, the underlines on top.
    all += highlightSelections_;
    all += diagnosticSelections_;
    setExtraSelections(all);
}

bool YamlEditor::viewportEvent(QEvent* event) {
    // Hovering the text gives the viewport (not this widget) the ToolTip event.
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QString text = diagnosticAt(help->pos());
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, viewport());
        return true;
    }
    return QPlainTextEdit::viewportEvent(event);
}

// --- gutter and banner ------------------------------------------------------------------------------

void YamlEditor::setStatusBanner(const QString& text) {
    banner_->setText(text);
    banner_->setToolTip(text);
    banner_->setVisible(!text.isEmpty());
    layoutChrome();
}

QString YamlEditor::statusBanner() const {
    return banner_->text();
}

int YamlEditor::gutterWidth() const {
    const QFontMetrics fm(font());
    int digits = 1;
    for (int n = std::max(1, blockCount()); n >= 10; n /= 10) ++digits;
    // Room for the marker, at least three digits (no jumps while a short file grows), a margin.
    return fm.height() + fm.horizontalAdvance(u'9') * std::max(3, digits) + fm.horizontalAdvance(u' ');
}

void YamlEditor::layoutChrome() {
    const int width = gutterWidth();
    setViewportMargins(width, bannerHeight_, 0, 0);
    const QRect cr = contentsRect();
    const int bannerWidth = viewport()->geometry().right() + 1 - cr.left();
    const int height = banner_->isHidden() ? 0 : banner_->heightForWidth(bannerWidth);
    if (height != bannerHeight_) {
        bannerHeight_ = height;
        setViewportMargins(width, bannerHeight_, 0, 0);
    }
    banner_->setGeometry(cr.left(), cr.top(), bannerWidth, bannerHeight_);
    const QRect vp = viewport()->geometry();
    gutter_->setGeometry(cr.left(), vp.top(), width, vp.height());
}

void YamlEditor::resizeEvent(QResizeEvent* event) {
    QPlainTextEdit::resizeEvent(event);
    layoutChrome();
}

void YamlEditor::changeEvent(QEvent* event) {
    QPlainTextEdit::changeEvent(event);
    if (event->type() == QEvent::FontChange) {
        setTabStopDistance(fontMetrics().horizontalAdvance(u' ') * 2);
        layoutChrome();
    }
}

QString YamlEditor::gutterToolTip(int y) const {
    for (QTextBlock b = firstVisibleBlock(); b.isValid(); b = b.next()) {
        const QRectF r = blockBoundingGeometry(b).translated(contentOffset());
        if (r.top() > y) break;
        if (r.bottom() >= y) return diagnosticsOnLine(b.blockNumber() + 1);
    }
    return {};
}

void YamlEditor::paintGutter(QPaintEvent* event) {
    QPainter p(gutter_);
    const QRect area = event->rect();
    p.fillRect(area, QColor(244, 244, 244));
    const int width = gutter_->width();
    const QFontMetrics fm(font());
    const int current = textCursor().blockNumber();
    const auto& markers = markerLines();
    const int markerSize = std::max(5, fm.height() * 11 / 20);

    QTextBlock block = firstVisibleBlock();
    int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
    int bottom = top + qRound(blockBoundingRect(block).height());
    while (block.isValid() && top <= area.bottom()) {
        const int number = block.blockNumber();
        if (block.isVisible() && bottom >= area.top()) {
            if (number + 1 >= highlightFirst_ && number + 1 <= highlightLast_)
                p.fillRect(0, top, width, bottom - top, highlightColor());
            if (auto m = markers.constFind(number); m != markers.cend()) {
                p.setRenderHint(QPainter::Antialiasing);
                p.setPen(Qt::NoPen);
                p.setBrush(*m ? errorColor() : warningColor());
                const int x = (fm.height() - markerSize) / 2 + 1;
                p.drawEllipse(QRect(x, top + (bottom - top - markerSize) / 2, markerSize, markerSize));
            }
            p.setPen(number == current ? colors::text() : QColor(150, 150, 150));
            p.drawText(0, top, width - fm.horizontalAdvance(u' ') / 2 - 2, bottom - top,
                       Qt::AlignRight | Qt::AlignVCenter, QString::number(number + 1));
        }
        block = block.next();
        top = bottom;
        bottom = top + qRound(blockBoundingRect(block).height());
    }
    p.setPen(QColor(222, 222, 222));
    p.drawLine(width - 1, area.top(), width - 1, area.bottom());
}

} // namespace tp::ui
