// Hostile and huge input: every case ends in seconds with a located message naming the limit it hit, or
// with a correct result, instead of running until time or memory run out. The inputs are generated here.
// Nothing here is timed (a slow or sanitized build must pass too): a hang is caught by ctest's TIMEOUT.
#include "build.h"
#include "document_io.h"
#include "input_limits.h"
#include "yaml_reader.h"

#include <QtTest>

#include <sys/stat.h>

#include <fstream>
#include <string>

namespace {

QString all(const tp::Build& b) {
    return QString::fromStdString(b.diags.formatAll());
}

// The one error of `b`, which must contain `message`, at `line`:`column` of `file`.
void checkOneError(const tp::Build& b, const std::string& file, int line, int column, const char* message) {
    QVERIFY2(!b.runnable(), qPrintable(all(b)));
    QCOMPARE(b.diags.errorCount(), 1);
    for (const auto& d : b.diags.all()) {
        if (d.severity != tp::Severity::Error) continue;
        QVERIFY2(d.message.find(message) != std::string::npos, d.message.c_str());
        QCOMPARE(QString::fromStdString(d.loc.fileName()), QString::fromStdString(file));
        QCOMPARE(d.loc.line, line);
        QCOMPARE(d.loc.column, column);
    }
}

// Billion laughs: ten aliases of the level below, nine levels deep (10^9 values once copied).
std::string aliasBomb() {
    std::string s = "vars: {x: 0}\nnodes:\n  a: {type: action, assign: {x: 1}}\nlol0: &l0 [a]\n";
    for (int i = 1; i <= 9; ++i) {
        s += "lol" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) s += (k ? ", *l" : "*l") + std::to_string(i - 1);
        s += "]\n";
    }
    return s;
}

// Restores the process-wide limits a test lowered.
struct LimitsGuard {
    tp::InputLimits saved = tp::inputLimits();
    ~LimitsGuard() { tp::inputLimits() = saved; }
};

} // namespace

class TestHostileInput : public QObject {
    Q_OBJECT

  private slots:
    void aliasBombStopsAtTheLimit();
    void aliasesWithinTheLimitAreCopies();
    void templateThatDoublesItsArgument();
    void templateThatInstantiatesItselfFourTimes();
    void specialFilesAreRefused();
    void specialFileAsAnImport();
    void fileOverTheSizeLimit();
    void longNamesSurviveSaveAndReload();
    void millionNodesInOneSequence();
    void sizesParseAndPrint();
};

void TestHostileInput::aliasBombStopsAtTheLimit() {
    auto b = tp::buildFromText(aliasBomb(), "bomb.yaml");
    QVERIFY2(!b->runnable(), qPrintable(all(*b)));
    const QString text = all(*b);
    QVERIFY2(text.contains("bomb.yaml:") &&
                 text.contains("aliases in this file copy in more than 1000000 values"),
             qPrintable(text));
    QCOMPARE(text.count("aliases in this file"), 1);
    QVERIFY2(text.contains("bomb.yaml:10:"), qPrintable(text)); // in lol6, where the copies pass 10^6
    QVERIFY2(text.contains("--max-alias-nodes"), qPrintable(text));
}

void TestHostileInput::aliasesWithinTheLimitAreCopies() {
    LimitsGuard guard;
    const std::string text = "vars: {x: 0}\nnodes:\n  s: {type: sequence, children: &kids [a, b]}\n"
                             "  t: {type: sequence, children: *kids}\n  a: {type: action, assign: {x: 1}}\n"
                             "  b: {type: action, assign: {x: 2}}\n  r: {type: selector, children: [s, t]}\n";
    tp::inputLimits().maxAliasNodes = 3; // the list and its two names
    tp::Diagnostics d;
    auto v = tp::readYaml(text, "a.yaml", d);
    QVERIFY(v && !d.hasErrors());
    QCOMPARE(v->find("nodes")->find("t")->find("children")->items().size(), std::size_t(2));
    tp::inputLimits().maxAliasNodes = 2;
    tp::Diagnostics d2;
    v = tp::readYaml(text, "a.yaml", d2);
    QVERIFY(d2.hasErrors());
    QCOMPARE(d2.all().front().loc.line, 4);
    QCOMPARE(d2.all().front().loc.column, 33); // at the alias `*kids`
}

void TestHostileInput::templateThatDoublesItsArgument() {
    const std::string text = R"(templates:
  grow:
    args: {required: [child, n]}
    nodes:
      $name: {type: sequence, children: [~a]}
      ~a: {type: t/grow, child: $child, n: $n$n}
nodes:
  r: {type: t/grow, child: x, n: abcdefgh}
  x: {type: action, assign: {v: 1}}
)";
    tp::BuildOptions opt;
    opt.expand.maxDepth = 1000; // so that the text budget, not the depth, is what stops it
    auto b = tp::buildFromText(text, "grow.yaml", opt);
    checkOneError(*b, "grow.yaml", 8, 3, "template expansion produces more than 128 MB of text");
    QVERIFY2(all(*b).contains("while expanding instance `r` of template `grow`"), qPrintable(all(*b)));
}

void TestHostileInput::templateThatInstantiatesItselfFourTimes() {
    const std::string text = R"(templates:
  four:
    args: {required: [n]}
    nodes:
      $name: {type: sequence, children: [~a, ~b, ~c, ~d]}
      ~a: {type: t/four, n: a$n}
      ~b: {type: t/four, n: b$n}
      ~c: {type: t/four, n: c$n}
      ~d: {type: t/four, n: d$n}
nodes:
  r: {type: t/four, n: x}
)";
    auto b = tp::buildFromText(text, "four.yaml");
    // One message, at the instance where depth ran out, and nothing else.
    QVERIFY2(!b->runnable(), qPrintable(all(*b)));
    QCOMPARE(b->diags.errorCount(), 1);
    QVERIFY2(all(*b).contains("four.yaml:6:7: error: templates nested deeper than 64 levels"),
             qPrintable(all(*b)));
}

void TestHostileInput::specialFilesAreRefused() {
    tp::Diagnostics d;
    QVERIFY(!tp::readTextFile("/dev/zero", d));
    QVERIFY2(QString::fromStdString(d.formatAll()).contains("/dev/zero: error: is not a regular file"),
             d.formatAll().c_str());
    QTemporaryDir dir;
    const std::string fifo = dir.filePath("pipe.yaml").toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    auto b = tp::buildFromFile(fifo); // would block on open if it were opened
    QVERIFY(!b->runnable());
    QVERIFY2(all(*b).contains("is not a regular file (a device, FIFO or socket)"), qPrintable(all(*b)));
}

void TestHostileInput::specialFileAsAnImport() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("main.yaml").toStdString();
    std::ofstream(path) << "import: [/dev/zero]\nnodes:\n  a: {type: action, assign: {x: 1}}\n";
    auto b = tp::buildFromFile(path);
    QVERIFY(!b->runnable());
    const QString text = all(*b);
    QVERIFY2(text.contains("is not a regular file"), qPrintable(text));
    QVERIFY2(text.contains(QString::fromStdString(path) + ":1:"), qPrintable(text)); // at the import line
}

void TestHostileInput::fileOverTheSizeLimit() {
    LimitsGuard guard;
    tp::inputLimits().maxFileBytes = 1024;
    QTemporaryDir dir;
    const std::string path = dir.filePath("big.yaml").toStdString();
    {
        std::ofstream out(path);
        out << "nodes:\n";
        for (int i = 0; i < 100; ++i) out << "  a" << i << ": {type: action, assign: {x: 1}}\n";
    }
    auto b = tp::buildFromFile(path);
    QVERIFY(!b->runnable());
    QVERIFY2(all(*b).contains("more than the limit of 1 KB for one file (raise it with --max-file-size)"),
             qPrintable(all(*b)));
}

// YAML allows an implicit key of at most 1,024 characters; a longer node name is still written so that it
// reads back (as an explicit `? key`), the expanded document too.
void TestHostileInput::longNamesSurviveSaveAndReload() {
    const std::string name(3000, 'n');
    const std::string text = "vars: {x: 0}\nnodes:\n  r: {type: t/sequence_star, children: [" + name +
                             "]}\n  ? " + name + "\n  : {type: action, assign: {x: 1}}\n";
    auto b = tp::buildFromText(text, "long.yaml");
    QVERIFY2(b->runnable(), qPrintable(all(*b)));
    for (const tp::Document& doc : {*b->document, tp::expandedDocument(*b)}) {
        const std::string saved = tp::saveDocument(doc);
        tp::Diagnostics d;
        auto back = tp::parseDocument(saved, "saved.yaml", d);
        QVERIFY2(back && !d.hasErrors(), d.formatAll().c_str());
        QVERIFY(*back == doc);
        auto rebuilt = tp::buildFromText(saved, "saved.yaml");
        QVERIFY2(rebuilt->runnable(), qPrintable(all(*rebuilt)));
    }
}

// A flat sequence of a million nodes (the root and 999,999 conditions: the default node limit) loads.
void TestHostileInput::millionNodesInOneSequence() {
    constexpr int kNodes = 999'999;
    std::string text = "vars: {x: 0}\nnodes:\n  root: {type: sequence, children: [";
    text.reserve(60u * kNodes);
    for (int i = 0; i < kNodes; ++i) text += (i ? ", c" : "c") + std::to_string(i);
    text += "]}\n";
    for (int i = 0; i < kNodes; ++i) text += "  c" + std::to_string(i) + ": {type: condition, S: x = 0}\n";
    auto b = tp::buildFromText(text, "flat.yaml");
    const QString diags = all(*b);
    // Within the node limit: it builds; the tree has every node.
    QVERIFY2(b->runnable(), qPrintable(diags.left(2000)));
    QCOMPARE(b->tree.nodes.size(), std::size_t(kNodes + 1));
}

void TestHostileInput::sizesParseAndPrint() {
    std::uint64_t v = 0;
    QVERIFY(tp::parseSize("256M", v));
    QCOMPARE(v, std::uint64_t(256) << 20);
    QVERIFY(tp::parseSize("1000", v));
    QCOMPARE(v, std::uint64_t(1000));
    QVERIFY(tp::parseSize("2g", v));
    QCOMPARE(v, std::uint64_t(2) << 30);
    QVERIFY(!tp::parseSize("0", v));
    QVERIFY(!tp::parseSize("12MB", v));
    QVERIFY(!tp::parseSize("-1", v));
    QVERIFY(!tp::parseSize("99999999999999999999", v));
    QCOMPARE(QString::fromStdString(tp::describeBytes(256ull << 20)), QStringLiteral("256 MB"));
    QCOMPARE(QString::fromStdString(tp::describeBytes(1536)), QStringLiteral("1.5 KB"));
    QCOMPARE(QString::fromStdString(tp::describeBytes(7)), QStringLiteral("7 bytes"));
}

QTEST_APPLESS_MAIN(TestHostileInput)
#include "test_hostile_input.moc"
