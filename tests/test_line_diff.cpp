// core/line_diff: the replacements it gives turn the old lines into the new ones, they are as few as the
// change (two lines changed far apart are two hunks, not the whole middle), and a change too large for
// the budget says so.
#include "line_diff.h"

#include <QRandomGenerator>
#include <QtTest>

#include <string>
#include <utility>
#include <vector>

using namespace tp;

namespace {

using Lines = std::vector<std::string>;

std::optional<std::vector<LineHunk>> diff(const Lines& a, const Lines& b, int maxEdits = 1000) {
    return diffLines(
        static_cast<int>(a.size()), static_cast<int>(b.size()), [&](int i, int j) { return a[i] == b[j]; },
        maxEdits);
}

// The old lines with the hunks applied, last to first.
Lines apply(Lines a, const Lines& b, const std::vector<LineHunk>& hunks) {
    for (auto h = hunks.rbegin(); h != hunks.rend(); ++h) {
        a.erase(a.begin() + h->aBegin, a.begin() + h->aEnd);
        a.insert(a.begin() + h->aBegin, b.begin() + h->bBegin, b.begin() + h->bEnd);
    }
    return a;
}

int edits(const std::vector<LineHunk>& hunks) {
    int n = 0;
    for (const LineHunk& h : hunks) n += (h.aEnd - h.aBegin) + (h.bEnd - h.bBegin);
    return n;
}

Lines numbered(int n) {
    Lines out;
    for (int i = 0; i < n; ++i) out.push_back("line " + std::to_string(i));
    return out;
}

} // namespace

class TestLineDiff : public QObject {
    Q_OBJECT
  private slots:
    void sameTextsHaveNoHunks() {
        const auto h = diff(numbered(50), numbered(50));
        QVERIFY(h);
        QVERIFY(h->empty());
        QVERIFY(diff({}, {})->empty());
    }

    void oneLineChangedIsOneHunk() {
        Lines b = numbered(100);
        b[40] = "changed";
        const auto h = diff(numbered(100), b);
        QVERIFY(h);
        QCOMPARE(h->size(), std::size_t(1));
        QCOMPARE(h->front(), (LineHunk{40, 41, 40, 41}));
    }

    void changesFarApartAreSeparateHunks() {
        // A structured edit: a children list near the top and a new declaration near the end.
        Lines a = numbered(2000), b = a;
        b[3] = "  root: {type: sequence, children: [a, b, new]}";
        b.insert(b.begin() + 1990, {"  new:", "    type: action"});
        const auto h = diff(a, b);
        QVERIFY(h);
        QCOMPARE(h->size(), std::size_t(2));
        QCOMPARE((*h)[0], (LineHunk{3, 4, 3, 4}));
        QCOMPARE((*h)[1], (LineHunk{1990, 1990, 1990, 1992}));
        QCOMPARE(apply(a, b, *h), b);
    }

    void insertionsAndDeletionsAtTheEnds() {
        const Lines a = numbered(10);
        Lines front = a, back = a, gone = a;
        const Lines none;
        front.insert(front.begin(), "first");
        back.push_back("last");
        gone.erase(gone.begin() + 7, gone.end());
        for (const Lines* b : {&std::as_const(front), &std::as_const(back), &std::as_const(gone), &none}) {
            const auto h = diff(a, *b);
            QVERIFY(h);
            QCOMPARE(apply(a, *b, *h), *b);
        }
        QCOMPARE(edits(*diff(a, front)), 1);
        QCOMPARE(edits(*diff(a, back)), 1);
        QCOMPARE(edits(*diff(a, gone)), 3);
        QCOMPARE(edits(*diff({}, a)), 10);
    }

    void aChangeBeyondTheBudgetIsRefused() {
        Lines a = numbered(300), b;
        for (int i = 0; i < 300; ++i) b.push_back("other " + std::to_string(i));
        QVERIFY(!diff(a, b, 100));
        const auto h = diff(a, b, 600);
        QVERIFY(h);
        QCOMPARE(apply(a, b, *h), b);
    }

    void randomEditsAreReproduced() {
        QRandomGenerator rng(7);
        for (int round = 0; round < 300; ++round) {
            Lines a;
            const int n = int(rng.bounded(40));
            for (int i = 0; i < n; ++i) a.push_back(std::string(1, char('a' + rng.bounded(4))));
            Lines b = a;
            const int changes = int(rng.bounded(6));
            for (int c = 0; c < changes; ++c) {
                const int at = b.empty() ? 0 : int(rng.bounded(int(b.size()) + 1));
                switch (rng.bounded(3)) {
                case 0:
                    b.insert(b.begin() + at, std::string(1, char('a' + rng.bounded(4))));
                    break;
                case 1:
                    if (at < int(b.size())) b.erase(b.begin() + at);
                    break;
                default:
                    if (at < int(b.size())) b[at] = "x";
                }
            }
            const auto h = diff(a, b);
            QVERIFY(h);
            QCOMPARE(apply(a, b, *h), b);
            // The shortest script: never more edits than the changes made (a replacement counts twice).
            QVERIFY2(edits(*h) <= 2 * changes, qPrintable(QString::number(round)));
            for (std::size_t i = 1; i < h->size(); ++i) QVERIFY((*h)[i - 1].aEnd < (*h)[i].aBegin);
        }
    }
};

QTEST_GUILESS_MAIN(TestLineDiff)
#include "test_line_diff.moc"
