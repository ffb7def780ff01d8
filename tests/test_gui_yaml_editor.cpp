// The YAML text pane (YamlEditor, YamlHighlighter) driven as a user would, offscreen: typing, keys,
// the cursor, diagnostics and their tooltips, highlighted lines, the banner, and the signals that tell
// user edits from programmatic ones. A picture with diagnostics is saved as yaml_editor.png in
// TREEPLATE_ARTIFACTS (default <tmp>/treeplate-artifacts) for a look by eye.
#include "yaml_editor.h"
#include "yaml_highlighter.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QTextBlock>
#include <QTextLayout>
#include <QToolTip>
#include <QVBoxLayout>

using namespace tp::ui;

namespace {

QString resource(const char* rel) {
    return QStringLiteral(TREEPLATE_RESOURCES "/") + QString::fromLatin1(rel);
}

QString readFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll());
}

// The Latch example with only the first line of its comment header: the lines of the paper's listing
// (the template from line 2, `example` on line 10, `c` on 11), as the tests below address them.
QString latchListing() {
    QStringList lines =
        readFile(QStringLiteral(TREEPLATE_RESOURCES "/examples/latch.yaml")).split(QLatin1Char('\n'));
    while (lines.size() > 1 && lines[1].startsWith(QLatin1Char('#'))) lines.removeAt(1);
    return lines.join(QLatin1Char('\n'));
}

QString artifactsDir() {
    QString dir = qEnvironmentVariable("TREEPLATE_ARTIFACTS", QDir::tempPath() + "/treeplate-artifacts");
    QDir().mkpath(dir);
    return dir;
}

void showSized(QWidget* w, int width, int height) {
    w->resize(width, height);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
}

// `count` lines "key_N: N" (1-based N).
QString numberedLines(int count) {
    QStringList lines;
    for (int i = 1; i <= count; ++i) lines << QStringLiteral("key_%1: %1").arg(i);
    return lines.join(u'\n');
}

void placeCursor(YamlEditor& e, int line, int column) {
    const QTextBlock b = e.document()->findBlockByNumber(line - 1);
    QTextCursor c(b);
    c.setPosition(b.position() + column - 1);
    e.setTextCursor(c);
}

QString lineText(const YamlEditor& e, int line) {
    return e.document()->findBlockByNumber(line - 1).text();
}

// The highlighter's format at a character of a line (1-based line, 0-based index in the line).
QTextCharFormat formatAt(const YamlEditor& e, int line, int index) {
    const QTextBlock b = e.document()->findBlockByNumber(line - 1);
    for (const QTextLayout::FormatRange& r : b.layout()->formats())
        if (index >= r.start && index < r.start + r.length) return r.format;
    return {};
}

bool sameLook(const QTextCharFormat& a, const QTextCharFormat& b) {
    return a.foreground() == b.foreground() && a.fontWeight() == b.fontWeight() &&
           a.fontItalic() == b.fontItalic();
}

QList<QTextEdit::ExtraSelection> waves(const YamlEditor& e) {
    QList<QTextEdit::ExtraSelection> out;
    for (const auto& s : e.extraSelections())
        if (s.format.underlineStyle() == QTextCharFormat::WaveUnderline) out << s;
    return out;
}

// The 0-based block numbers that full-width selections with a background other than the current
// line's cover, i.e. the highlighted lines.
QList<int> highlightedBlocks(const YamlEditor& e) {
    const QList<QTextEdit::ExtraSelection> all = e.extraSelections();
    QList<int> out;
    for (qsizetype i = 1; i < all.size(); ++i) // [0] is the current line
        if (all[i].format.boolProperty(QTextFormat::FullWidthSelection) &&
            all[i].format.hasProperty(QTextFormat::BackgroundBrush))
            out << all[i].cursor.blockNumber();
    return out;
}

// The viewport point in the middle of line:column's character.
QPoint pointAt(const YamlEditor& e, int line, int column) {
    const QTextBlock b = e.document()->findBlockByNumber(line - 1);
    QTextCursor c(b);
    c.setPosition(b.position() + column - 1);
    const QRect left = e.cursorRect(c);
    c.movePosition(QTextCursor::Right);
    const QRect right = e.cursorRect(c);
    return {(left.left() + right.left()) / 2, left.center().y()};
}

bool shortcutOverrideAccepted(QWidget* w, int key, Qt::KeyboardModifiers mods) {
    QKeyEvent ev(QEvent::ShortcutOverride, key, mods);
    ev.ignore(); // as the shortcut map sends it: accepting is the widget's claim
    QCoreApplication::sendEvent(w, &ev);
    return ev.isAccepted();
}

} // namespace

class TestGuiYamlEditor : public QObject {
    Q_OBJECT

  private slots:
    void setupIsAnEditorWithoutUndo();
    void typingEmitsEditedThenPausedOnce();
    void pasteCutAndDeleteAreEdits();
    void setTextKeepingViewIsSilentAndKeepsTheView();
    void diagnosticsAreUnderlinedWithTooltips();
    void diagnosticsSurviveLineHighlights();
    void highlightLinesTintsAndScrollsWithoutMovingTheCursor();
    void cursorMovesEmitTheLine();
    void enterKeepsAndAddsIndentation();
    void tabAndBackspaceWorkInTwoSpaces();
    void highlighterTellsTokensApart();
    void highlighterCarriesStateAcrossLines();
    void undoRedoKeysAreLeftToTheWindow();
    void bannerStaysAboveTheText();
    void largeFileStaysResponsive();
    void renderWithDiagnostics();
};

void TestGuiYamlEditor::setupIsAnEditorWithoutUndo() {
    YamlEditor e;
    QCOMPARE(e.objectName(), QStringLiteral("yamlEditor"));
    QVERIFY(!e.isUndoRedoEnabled());
    QCOMPARE(e.lineWrapMode(), QPlainTextEdit::NoWrap);
    QVERIFY(QFontInfo(e.font()).fixedPitch());
    QCOMPARE(e.pauseMs(), 300);
    QVERIFY(e.highlighter());
    QVERIFY(e.findChild<QWidget*>(QStringLiteral("yamlGutter")));
    QVERIFY(e.gutterWidth() > 0);
}

void TestGuiYamlEditor::typingEmitsEditedThenPausedOnce() {
    YamlEditor e;
    e.setPauseMs(120);
    showSized(&e, 400, 300);
    e.setFocus();
    QSignalSpy edited(&e, &YamlEditor::textEdited);
    QSignalSpy paused(&e, &YamlEditor::editingPaused);
    QTest::keyClicks(&e, "a: 1");
    QCOMPARE(e.toPlainText(), QStringLiteral("a: 1"));
    QCOMPARE(edited.count(), 4);
    QCOMPARE(paused.count(), 0); // restarted by each key
    QTRY_COMPARE(paused.count(), 1);
    QTest::qWait(300);
    QCOMPARE(paused.count(), 1);
    QTest::keyClick(&e, Qt::Key_Backspace);
    QCOMPARE(edited.count(), 5);
    QTRY_COMPARE(paused.count(), 2);
}

void TestGuiYamlEditor::pasteCutAndDeleteAreEdits() {
    YamlEditor e;
    showSized(&e, 400, 300);
    e.setTextKeepingView(QStringLiteral("a: 1\nb: 2"));
    e.setFocus();
    QSignalSpy edited(&e, &YamlEditor::textEdited);
    placeCursor(e, 2, 1);
    QTest::keyClick(&e, Qt::Key_Delete);
    QCOMPARE(lineText(e, 2), QStringLiteral(": 2"));
    QCOMPARE(edited.count(), 1);
    e.selectAll();
    QTest::keyClick(&e, Qt::Key_X, Qt::ControlModifier);
    QCOMPARE(e.toPlainText(), QString());
    QCOMPARE(edited.count(), 2);
    QApplication::clipboard()->setText(QStringLiteral("c: 3"));
    QTest::keyClick(&e, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(e.toPlainText(), QStringLiteral("c: 3"));
    QCOMPARE(edited.count(), 3);
}

void TestGuiYamlEditor::setTextKeepingViewIsSilentAndKeepsTheView() {
    YamlEditor e;
    e.setPauseMs(50);
    showSized(&e, 400, 300);
    QSignalSpy edited(&e, &YamlEditor::textEdited);
    QSignalSpy paused(&e, &YamlEditor::editingPaused);
    QSignalSpy moved(&e, &YamlEditor::cursorLineChanged);
    e.setTextKeepingView(numberedLines(300));
    QCOMPARE(e.blockCount(), 300);

    e.verticalScrollBar()->setValue(140);
    placeCursor(e, 150, 5);
    moved.clear();
    const int scrolled = e.verticalScrollBar()->value();
    QVERIFY(scrolled > 100);

    // As an undo would: a line inserted near the top, another changed below the cursor, a new end.
    QStringList lines = numberedLines(300).split(u'\n');
    lines.insert(2, QStringLiteral("inserted: yes"));
    lines[200] = QStringLiteral("changed: 1");
    lines << QStringLiteral("last: 0");
    const QString next = lines.join(u'\n');
    e.setTextKeepingView(next);
    QCOMPARE(e.toPlainText(), next);
    QCOMPARE(e.textCursor().blockNumber() + 1, 150);
    QCOMPARE(e.textCursor().positionInBlock() + 1, 5);
    QCOMPARE(e.verticalScrollBar()->value(), scrolled);
    QVERIFY(!e.document()->isUndoAvailable());

    // Shorter than the cursor's line and column: clamped.
    e.setTextKeepingView(QStringLiteral("a: 1\nbb"));
    QCOMPARE(e.textCursor().blockNumber(), 1);
    QCOMPARE(e.textCursor().positionInBlock(), 2);
    // Windows line ends read as one.
    e.setTextKeepingView(QStringLiteral("a: 1\r\nb: 2\r\n"));
    QCOMPARE(e.blockCount(), 3);
    QCOMPARE(lineText(e, 2), QStringLiteral("b: 2"));

    QTest::qWait(150);
    QCOMPARE(edited.count(), 0);
    QCOMPARE(paused.count(), 0);
    QCOMPARE(moved.count(), 0);
}

void TestGuiYamlEditor::diagnosticsAreUnderlinedWithTooltips() {
    YamlEditor e;
    showSized(&e, 560, 360);
    const QString latch = latchListing();
    QVERIFY(!latch.isEmpty());
    e.setTextKeepingView(latch);
    const QString example = lineText(e, 10);
    QVERIFY(example.contains(QStringLiteral("t/latch")));
    const int templ = static_cast<int>(example.indexOf(QStringLiteral("t/latch"))) + 1;
    const int child = static_cast<int>(lineText(e, 11).indexOf(QStringLiteral("x = 2"))) + 1;
    e.setDiagnostics({{10, templ, 0, true, QStringLiteral("unknown template `latch`")},
                      {11, child, 5, false, QStringLiteral("x is never written")},
                      {99, 1, 0, true, QStringLiteral("past the end: dropped")}});

    const auto w = waves(e);
    QCOMPARE(w.size(), 2);
    // Warnings first, errors on top.
    QCOMPARE(w[0].cursor.selectedText(), QStringLiteral("x = 2"));
    QCOMPARE(w[0].format.underlineColor().red(), 235);
    QCOMPARE(w[1].cursor.selectedText(), QStringLiteral("t/latch")); // length 0: the token
    QCOMPARE(w[1].cursor.blockNumber(), 9);
    QVERIFY(w[1].format.underlineColor().red() > 200 && w[1].format.underlineColor().green() < 60);

    QCOMPARE(e.diagnosticAt(pointAt(e, 10, templ)), QStringLiteral("unknown template `latch`"));
    QCOMPARE(e.diagnosticAt(pointAt(e, 10, templ + 6)), QStringLiteral("unknown template `latch`"));
    QCOMPARE(e.diagnosticAt(pointAt(e, 10, templ + 7)), QString()); // the comma after it
    QCOMPARE(e.diagnosticAt(pointAt(e, 10, 3)), QString());
    QCOMPARE(e.diagnosticAt(pointAt(e, 11, child + 2)), QStringLiteral("x is never written"));
    QCOMPARE(e.diagnosticsOnLine(10), QStringLiteral("unknown template `latch`"));
    QCOMPARE(e.diagnosticsOnLine(12), QString());

    // The real hover: a ToolTip event on the viewport shows the message.
    const QPoint at = pointAt(e, 10, templ + 2);
    QHelpEvent help(QEvent::ToolTip, at, e.viewport()->mapToGlobal(at));
    QCoreApplication::sendEvent(e.viewport(), &help);
    QTRY_COMPARE(QToolTip::text(), QStringLiteral("unknown template `latch`"));
    QToolTip::hideText();

    // A user edit before the range moves it along; the message still sits on its token.
    placeCursor(e, 10, 3);
    e.setFocus();
    QTest::keyClicks(&e, "my_");
    QCOMPARE(waves(e)[1].cursor.selectedText(), QStringLiteral("t/latch"));
    QCOMPARE(e.diagnosticAt(pointAt(e, 10, templ + 3)), QStringLiteral("unknown template `latch`"));

    e.setDiagnostics({});
    QVERIFY(waves(e).isEmpty());
    QCOMPARE(e.diagnosticAt(pointAt(e, 10, templ + 3)), QString());
}

void TestGuiYamlEditor::diagnosticsSurviveLineHighlights() {
    YamlEditor e;
    showSized(&e, 400, 300);
    e.setTextKeepingView(numberedLines(20));
    e.setDiagnostics({{3, 1, 0, true, QStringLiteral("bad key")}});
    QCOMPARE(waves(e).size(), 1);
    QCOMPARE(waves(e)[0].cursor.selectedText(), QStringLiteral("key_3"));
    e.setFocus();
    QTest::keyClick(&e, Qt::Key_Down);
    QTest::keyClick(&e, Qt::Key_Down);
    QCOMPARE(waves(e).size(), 1);
    e.highlightLines(2, 4);
    QCOMPARE(waves(e).size(), 1);
    QCOMPARE(highlightedBlocks(e), (QList<int>{1, 2, 3}));
    e.highlightLines(0, 0);
    QCOMPARE(waves(e).size(), 1);
    // A programmatic change re-places the diagnostics by line.
    e.setTextKeepingView(QStringLiteral("a: 1\nb: 2\nccc: 3"));
    QCOMPARE(waves(e).size(), 1);
    QCOMPARE(waves(e)[0].cursor.selectedText(), QStringLiteral("ccc"));
}

void TestGuiYamlEditor::highlightLinesTintsAndScrollsWithoutMovingTheCursor() {
    YamlEditor e;
    showSized(&e, 400, 300);
    e.setTextKeepingView(numberedLines(400));
    placeCursor(e, 2, 1);
    e.setFocus();
    QSignalSpy moved(&e, &YamlEditor::cursorLineChanged);

    e.highlightLines(6, 8);
    QCOMPARE(e.highlightedLines(), qMakePair(6, 8));
    QCOMPARE(highlightedBlocks(e), (QList<int>{5, 6, 7}));
    QCOMPARE(e.verticalScrollBar()->value(), 0); // already in view: no scrolling

    e.highlightLines(300, 303);
    QCOMPARE(highlightedBlocks(e), (QList<int>{299, 300, 301, 302}));
    // Both ends inside the viewport, away from its edges (centred, not just scrolled to).
    auto yOf = [&](int line) {
        return e.cursorRect(QTextCursor(e.document()->findBlockByNumber(line - 1))).center().y();
    };
    const int h = e.viewport()->height();
    QVERIFY2(yOf(300) > h / 5 && yOf(303) < h - h / 5,
             qPrintable(QStringLiteral("%1 %2 of %3").arg(yOf(300)).arg(yOf(303)).arg(h)));
    QCOMPARE(e.textCursor().blockNumber(), 1);
    QCOMPARE(moved.count(), 0);

    // Past the end: clamped. 0, 0 clears.
    e.highlightLines(399, 500);
    QCOMPARE(highlightedBlocks(e), (QList<int>{398, 399}));
    e.highlightLines(0, 0);
    QVERIFY(highlightedBlocks(e).isEmpty());
    QCOMPARE(e.highlightedLines(), qMakePair(0, 0));
    QCOMPARE(moved.count(), 0);

    // After a highlight the next move by the user reports its line even if it did not change.
    e.highlightLines(6, 8);
    QTest::keyClick(&e, Qt::Key_Right);
    QCOMPARE(moved.count(), 1);
    QCOMPARE(moved.last().at(0).toInt(), 2);
}

void TestGuiYamlEditor::cursorMovesEmitTheLine() {
    YamlEditor e;
    showSized(&e, 400, 300);
    e.setTextKeepingView(numberedLines(30));
    e.setFocus();
    QSignalSpy moved(&e, &YamlEditor::cursorLineChanged);

    QTest::keyClick(&e, Qt::Key_Down);
    QCOMPARE(moved.count(), 1);
    QCOMPARE(moved.last().at(0).toInt(), 2);
    QCOMPARE(moved.last().at(1).toInt(), 1);
    QTest::keyClick(&e, Qt::Key_End); // same line: no signal
    QCOMPARE(moved.count(), 1);
    QTest::keyClick(&e, Qt::Key_Down);
    QCOMPARE(moved.last().at(0).toInt(), 3);
    QCOMPARE(moved.last().at(1).toInt(), 9); // "key_3: 3" has 8 characters: past the last one

    // A click just right of the boundary before column 3.
    QTextCursor at(e.document()->findBlockByNumber(4));
    at.setPosition(at.position() + 2);
    QTest::mouseClick(e.viewport(), Qt::LeftButton, {}, e.cursorRect(at).center() + QPoint(1, 0));
    QCOMPARE(moved.count(), 3);
    QCOMPARE(moved.last().at(0).toInt(), 5);
    QCOMPARE(moved.last().at(1).toInt(), 3);

    // goTo: a move on the user's behalf (a click in the Problems list).
    e.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&e));
    e.clearFocus();
    e.goTo(25, 4);
    QCOMPARE(moved.count(), 4);
    QCOMPARE(moved.last().at(0).toInt(), 25);
    QCOMPARE(moved.last().at(1).toInt(), 4);
    QCOMPARE(e.textCursor().blockNumber(), 24);
    QCOMPARE(e.textCursor().positionInBlock(), 3);
    QTRY_VERIFY(e.hasFocus());
}

void TestGuiYamlEditor::enterKeepsAndAddsIndentation() {
    YamlEditor e;
    showSized(&e, 400, 300);
    e.setFocus();
    QTest::keyClicks(&e, "nodes:");
    QTest::keyClick(&e, Qt::Key_Return);
    QCOMPARE(lineText(e, 2), QStringLiteral("  "));
    QTest::keyClicks(&e, "a:   # the first");
    QTest::keyClick(&e, Qt::Key_Return);
    QCOMPARE(lineText(e, 3), QStringLiteral("    "));
    QTest::keyClicks(&e, "type: action");
    QTest::keyClick(&e, Qt::Key_Return);
    QCOMPARE(lineText(e, 4), QStringLiteral("    ")); // kept
    QTest::keyClicks(&e, "- b:");
    QTest::keyClick(&e, Qt::Key_Return);
    QCOMPARE(lineText(e, 5), QStringLiteral("        ")); // under b, past the "- "
    QTest::keyClicks(&e, "S: \"x: \"");
    QTest::keyClick(&e, Qt::Key_Return, Qt::ShiftModifier); // a line end too, not U+2028
    QCOMPARE(lineText(e, 6), QStringLiteral("        "));   // the colon is in the string
    QCOMPARE(e.blockCount(), 6);
    QVERIFY(!e.toPlainText().contains(QChar::LineSeparator));
}

void TestGuiYamlEditor::tabAndBackspaceWorkInTwoSpaces() {
    YamlEditor e;
    showSized(&e, 400, 300);
    e.setFocus();
    QSignalSpy edited(&e, &YamlEditor::textEdited);
    QTest::keyClick(&e, Qt::Key_Tab);
    QCOMPARE(e.toPlainText(), QStringLiteral("  "));
    QVERIFY(e.hasFocus()); // not a focus change
    QTest::keyClick(&e, Qt::Key_Tab);
    QTest::keyClicks(&e, "a: 1");
    QCOMPARE(e.toPlainText(), QStringLiteral("    a: 1"));
    QVERIFY(edited.count() > 0);
    placeCursor(e, 1, 5);
    QTest::keyClick(&e, Qt::Key_Backspace); // in the indentation: two at once
    QCOMPARE(e.toPlainText(), QStringLiteral("  a: 1"));
    QTest::keyClick(&e, Qt::Key_End);
    QTest::keyClick(&e, Qt::Key_Backspace); // elsewhere: one
    QCOMPARE(e.toPlainText(), QStringLiteral("  a: "));

    // Lines of a selection: in and out.
    e.setTextKeepingView(QStringLiteral("a: 1\nb: 2\n\nc: 3"));
    e.selectAll();
    QTest::keyClick(&e, Qt::Key_Tab);
    QCOMPARE(e.toPlainText(), QStringLiteral("  a: 1\n  b: 2\n\n  c: 3"));
    QTest::keyClick(&e, Qt::Key_Backtab, Qt::ShiftModifier);
    QCOMPARE(e.toPlainText(), QStringLiteral("a: 1\nb: 2\n\nc: 3"));
}

void TestGuiYamlEditor::highlighterTellsTokensApart() {
    YamlEditor e;
    const QString latch = latchListing();
    e.setTextKeepingView(latch);
    const YamlHighlighter* h = e.highlighter();
    using K = YamlHighlighter;
    auto at = [&](int line, const char* what, int offset = 0) {
        const int i = static_cast<int>(lineText(e, line).indexOf(QLatin1String(what)));
        return i < 0 ? QTextCharFormat() : formatAt(e, line, i + offset);
    };
    // Line 3: "  latch:                       # remembers …": a key and a comment.
    const QTextCharFormat key = at(3, "latch"), comment = at(3, "#");
    QVERIFY(sameLook(key, h->formatOf(K::Key)));
    QVERIFY(sameLook(comment, h->formatOf(K::Comment)));
    QVERIFY(key.foreground() != comment.foreground());
    QVERIFY(sameLook(at(1, "#"), h->formatOf(K::Comment)));     // a whole-line comment
    QVERIFY(sameLook(at(1, "Latch"), h->formatOf(K::Comment))); // `S or F` in it is not a state word
    QVERIFY(sameLook(at(6, "skipper"), h->formatOf(K::NodeType)));
    QVERIFY(sameLook(at(6, "~mask"), h->formatOf(K::Substitution)));
    QCOMPARE(at(6, "$name").foreground(), h->formatOf(K::Substitution).foreground()); // a key, substituted
    QVERIFY(sameLook(at(7, "__STATE__"), h->formatOf(K::StateRef)));
    QCOMPARE(at(7, "$child = S").foreground(), h->formatOf(K::Substitution).foreground());
    QVERIFY(sameLook(at(7, "SUCCESS"), h->formatOf(K::Success)));
    QVERIFY(sameLook(at(7, "FAILURE"), h->formatOf(K::Failure)));
    QVERIFY(sameLook(at(7, "default"), h->formatOf(K::Keyword)));
    QVERIFY(sameLook(at(10, "t/latch"), h->formatOf(K::TemplatedType)));
    QVERIFY(sameLook(at(11, "1,"), h->formatOf(K::Number)));
    QVERIFY(sameLook(at(11, "condition"), h->formatOf(K::NodeType)));
    QVERIFY(sameLook(at(11, "c:"), h->formatOf(K::Key)));

    e.setTextKeepingView(QStringLiteral("---\n"
                                        "a: &base {x: \"it's # not\", y: 'q', on: true}\n"
                                        "b: *base\n"
                                        "c: [S, F, R, ~]\n"
                                        "d: sequence of events\n"
                                        "...\n"));
    QVERIFY(sameLook(formatAt(e, 1, 0), h->formatOf(K::DocumentMarker)));
    QVERIFY(sameLook(at(2, "&base"), h->formatOf(K::Anchor)));
    QVERIFY(sameLook(at(2, "\"it's"), h->formatOf(K::String)));
    QVERIFY(sameLook(at(2, "# not"), h->formatOf(K::String))); // inside quotes: no comment
    QVERIFY(sameLook(at(2, "'q'"), h->formatOf(K::String)));
    QVERIFY(sameLook(at(2, "x:"), h->formatOf(K::Key))); // keys inside { }
    QVERIFY(sameLook(at(2, "true"), h->formatOf(K::Keyword)));
    QVERIFY(sameLook(at(3, "*base"), h->formatOf(K::Anchor)));
    QVERIFY(sameLook(at(4, "S"), h->formatOf(K::Success)));
    QVERIFY(sameLook(at(4, "F"), h->formatOf(K::Failure)));
    QVERIFY(sameLook(at(4, "R"), h->formatOf(K::Running)));
    QVERIFY(sameLook(at(4, "~"), h->formatOf(K::Keyword)));
    QVERIFY(!sameLook(at(5, "sequence"), h->formatOf(K::NodeType))); // only as a whole value
    QVERIFY(sameLook(formatAt(e, 6, 0), h->formatOf(K::DocumentMarker)));

    // Every kind its own look.
    for (int a = 0; a < K::KindCount; ++a)
        for (int b = a + 1; b < K::KindCount; ++b)
            QVERIFY2(!sameLook(h->formatOf(K::Kind(a)), h->formatOf(K::Kind(b))),
                     qPrintable(QStringLiteral("%1 %2").arg(a).arg(b)));
}

void TestGuiYamlEditor::highlighterCarriesStateAcrossLines() {
    YamlEditor e;
    const YamlHighlighter* h = e.highlighter();
    using K = YamlHighlighter;
    e.setTextKeepingView(QStringLiteral("doc: |\n"
                                        "  text: not a key # nor a comment\n"
                                        "\n"
                                        "  more\n"
                                        "next: [a,\n"
                                        "  b: 1]\n"
                                        "s: \"open\n"
                                        "  still: open\" \n"
                                        "after: 1\n"));
    QVERIFY(sameLook(formatAt(e, 2, 2), h->formatOf(K::String)));
    QVERIFY(sameLook(formatAt(e, 2, 20), h->formatOf(K::String)));
    QVERIFY(sameLook(formatAt(e, 4, 2), h->formatOf(K::String)));
    QVERIFY(sameLook(formatAt(e, 5, 0), h->formatOf(K::Key))); // the block scalar ended
    QVERIFY(sameLook(formatAt(e, 6, 2), h->formatOf(K::Key)));
    QVERIFY(sameLook(formatAt(e, 6, 5), h->formatOf(K::Number)));
    QVERIFY(sameLook(formatAt(e, 8, 2), h->formatOf(K::String))); // the quote continues
    QVERIFY(sameLook(formatAt(e, 9, 0), h->formatOf(K::Key)));

    // Typing the closing quote on line 7 re-colours the lines below it.
    QTextCursor c(e.document()->findBlockByNumber(6));
    c.movePosition(QTextCursor::EndOfBlock);
    c.insertText(QStringLiteral("\""));
    QVERIFY(sameLook(formatAt(e, 8, 2), h->formatOf(K::Key)));
}

void TestGuiYamlEditor::undoRedoKeysAreLeftToTheWindow() {
    QWidget window;
    auto* e = new YamlEditor(&window);
    auto* layout = new QVBoxLayout(&window);
    layout->addWidget(e);
    auto* undo = new QAction(QStringLiteral("Undo"), &window);
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    auto* redo = new QAction(QStringLiteral("Redo"), &window);
    redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    window.addAction(undo);
    window.addAction(redo);
    showSized(&window, 400, 300);
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    e->setTextKeepingView(QStringLiteral("a: 1"));
    e->setFocus();
    QTRY_VERIFY(e->hasFocus());

    QVERIFY(!shortcutOverrideAccepted(e, Qt::Key_Z, Qt::ControlModifier));
    QVERIFY(!shortcutOverrideAccepted(e, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier));
    QVERIFY(!shortcutOverrideAccepted(e, Qt::Key_Y, Qt::ControlModifier));
    QVERIFY(shortcutOverrideAccepted(e, Qt::Key_C, Qt::ControlModifier)); // the editor keeps its own

    QSignalSpy undone(undo, &QAction::triggered);
    QSignalSpy redone(redo, &QAction::triggered);
    QTest::keyClick(e, Qt::Key_Z, Qt::ControlModifier);
    QTest::keyClick(e, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(undone.count(), 1);
    QCOMPARE(redone.count(), 1);
    QCOMPARE(e->toPlainText(), QStringLiteral("a: 1"));

    // Without window actions the keys still do nothing to the text (and are not swallowed).
    window.removeAction(undo);
    QKeyEvent press(QEvent::KeyPress, Qt::Key_Z, Qt::ControlModifier);
    QCoreApplication::sendEvent(e, &press);
    QVERIFY(!press.isAccepted());
    QCOMPARE(e->toPlainText(), QStringLiteral("a: 1"));
}

void TestGuiYamlEditor::bannerStaysAboveTheText() {
    YamlEditor e;
    showSized(&e, 420, 300);
    e.setTextKeepingView(numberedLines(100));
    auto* banner = e.findChild<QLabel*>(QStringLiteral("yamlBanner"));
    QVERIFY(banner);
    QVERIFY(!banner->isVisible());
    const int viewportTop = e.viewport()->geometry().top();

    e.setStatusBanner(QStringLiteral("The text has errors: the canvas shows the last good tree."));
    QVERIFY(banner->isVisible());
    QCOMPARE(e.statusBanner(), banner->text());
    QVERIFY(banner->height() > 0);
    QVERIFY(banner->geometry().bottom() < e.viewport()->geometry().top());
    auto* gutter = e.findChild<QWidget*>(QStringLiteral("yamlGutter"));
    QCOMPARE(gutter->geometry().top(), e.viewport()->geometry().top());
    const QRect before = banner->geometry();
    e.verticalScrollBar()->setValue(50);
    QCOMPARE(banner->geometry(), before);

    e.setStatusBanner({});
    QVERIFY(!banner->isVisible());
    QCOMPARE(e.viewport()->geometry().top(), viewportTop);
}

// 20 000 lines and 3 000 diagnostics (a badly broken generated file): loading, an undo-like
// replacement, re-diagnosing and moving the cursor stay interactive. Times are printed for the record.
void TestGuiYamlEditor::largeFileStaysResponsive() {
    YamlEditor e;
    showSized(&e, 600, 400);
    QStringList lines;
    for (int i = 0; i < 5000; ++i)
        lines << QStringLiteral("  node_%1:  # n%1").arg(i) << QStringLiteral("    type: condition")
              << QStringLiteral("    S: __STATE__$child = SUCCESS") << QStringLiteral("    R: default");
    const QString text = lines.join(u'\n');
    QList<EditorDiagnostic> diagnostics;
    for (int i = 0; i < 3000; ++i)
        diagnostics.append({i * 6 + 3, 8, 0, i % 3 == 0, QStringLiteral("d%1").arg(i)});

    QElapsedTimer t;
    t.start();
    e.setTextKeepingView(text);
    QApplication::processEvents();
    const qint64 load = t.restart();
    e.setDiagnostics(diagnostics);
    QApplication::processEvents();
    const qint64 diagnose = t.restart();
    lines[10000] = QStringLiteral("    S: x = 1");
    e.setTextKeepingView(lines.join(u'\n'));
    QApplication::processEvents();
    const qint64 replace = t.restart();
    e.setFocus();
    for (int i = 0; i < 50; ++i) {
        QTest::keyClick(&e, Qt::Key_PageDown);
        QApplication::processEvents();
    }
    const qint64 moves = t.restart();
    e.highlightLines(15000, 15003);
    QApplication::processEvents();
    const qint64 highlight = t.elapsed();
    qInfo("load %lld ms, 3000 diagnostics %lld ms, replace %lld ms, 50 page moves %lld ms, highlight %lld ms",
          load, diagnose, replace, moves, highlight);
    QCOMPARE(waves(e).size(), 3000);
    QVERIFY(load < 5000 && diagnose < 2000 && replace < 2000 && moves < 5000 && highlight < 1000);
}

void TestGuiYamlEditor::renderWithDiagnostics() {
    YamlEditor e;
    showSized(&e, 720, 340);
    const QString latch = latchListing();
    e.setTextKeepingView(latch);
    const int templ = static_cast<int>(lineText(e, 10).indexOf(QStringLiteral("t/latch"))) + 1;
    const int x2 = static_cast<int>(lineText(e, 11).indexOf(QStringLiteral("x = 2"))) + 1;
    e.setDiagnostics({{10, templ, 0, true, QStringLiteral("unknown template `latch`")},
                      {11, x2, 5, false, QStringLiteral("x = 2 never holds: no sample sets x to 2")},
                      {4, 5, 4, false, QStringLiteral("`args` is not used")}});
    e.setStatusBanner(QStringLiteral("The text has errors: the canvas shows the last good tree."));
    e.highlightLines(6, 7);
    placeCursor(e, 11, 5);
    e.setFocus();
    QApplication::processEvents();
    const QString path = artifactsDir() + "/yaml_editor.png";
    QVERIFY(e.grab().save(path));
    qInfo("saved %s", qPrintable(path));

    // A longer file, scrolled: the banner over a vertical scroll bar, a highlight across a blank line.
    e.setTextKeepingView(readFile(resource("../../shared/examples/abtm/flight_test.yaml")));
    e.setDiagnostics({{33, 5, 0, true, QStringLiteral("`assign` needs a map")},
                      {35, 1, 0, false, QStringLiteral("a warning on a blank line")}});
    e.highlightLines(31, 35);
    QApplication::processEvents();
    QVERIFY(e.verticalScrollBar()->isVisible());
    QVERIFY(e.grab().save(artifactsDir() + "/yaml_editor_scrolled.png"));
}

QTEST_MAIN(TestGuiYamlEditor)
#include "test_gui_yaml_editor.moc"
