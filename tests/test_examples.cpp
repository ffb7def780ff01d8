// The bundled examples (resources/examples): each loads, and runs as its comment header says. What the
// headers claim (a node's state at tick K, a variable's value) is written out here per file; errors.yaml's
// header numbers the lines of its errors, which are read from it and compared with the diagnostics; and
// every `treeplate-cli ...` command a header suggests is run as written, from the examples folder.
#include "engine_test_util.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <map>
#include <set>

using namespace tp;
using namespace tp::test;

namespace {

QString examplesDir() {
    return QStringLiteral(TREEPLATE_RESOURCES "/examples");
}

std::string examplePath(const QString& name) {
    return (examplesDir() + QLatin1Char('/') + name).toStdString();
}

// The comment lines at the top of `name`, without their `#`.
QStringList header(const QString& name) {
    QFile f(examplesDir() + QLatin1Char('/') + name);
    QStringList out;
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return out;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (!line.startsWith(QLatin1Char('#'))) break;
        out << line.mid(1).trimmed();
    }
    return out;
}

std::unique_ptr<Build> build(const QString& name, const QString& samples = {}) {
    BuildOptions opt;
    if (!samples.isEmpty()) opt.samplesFile = examplePath(samples);
    return buildFromFile(examplePath(name), opt);
}

// The state letters of each of `nodes`, tick after tick: {"main": "RRS", ...}.
std::map<std::string, std::string> histories(const Build& b, const std::vector<std::string>& nodes,
                                             int ticks) {
    Executor ex(b.program);
    std::map<std::string, std::string> out;
    for (int t = 0; t < ticks; ++t) {
        ex.tick();
        for (const std::string& n : nodes) out[n] += stateLetter(ex.state(b.tree.find(n)));
    }
    return out;
}

// A numeric variable after `ticks` ticks.
double valueAfter(const Build& b, const std::string& var, int ticks) {
    Executor ex(b.program);
    for (int t = 0; t < ticks; ++t) ex.tick();
    return ex.memory()[b.program.slot(var)];
}

#define VERIFY_RUNNABLE(b)                                                                                   \
    QVERIFY2((b)->runnable() && !(b)->diags.hasErrors(), (b)->diags.formatAll().c_str())

} // namespace

class TestExamples : public QObject {
    Q_OBJECT
  private slots:
    void everyExampleIsCovered();
    void everyExampleHasATitleAndWhatToTry();
    void latch();
    void sequenceStar();
    void robotFetchWithItsSamplesFile();
    void deliveryOnJavaScript();
    void patrolImportsTheLibrary();
    void libraryHasOnlyTemplates();
    void errorsAreWhereTheHeaderSays();
    void headerCommandsRun_data();
    void headerCommandsRun();
};

// The files of the folder are exactly those tested here: a new example needs its test.
void TestExamples::everyExampleIsCovered() {
    const QStringList files =
        QDir(examplesDir()).entryList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name);
    QCOMPARE(files,
             QStringList({"delivery_js.yaml", "errors.yaml", "latch.yaml", "patrol.yaml", "robot_fetch.yaml",
                          "robot_fetch_input.yaml", "sequence_star.yaml", "skills_library.yaml"}));
}

// A title on the first line (File > Open Example shows it) and a "Try:" list below it.
void TestExamples::everyExampleHasATitleAndWhatToTry() {
    for (const QString& f : QDir(examplesDir()).entryList({QStringLiteral("*.yaml")}, QDir::Files)) {
        const QStringList h = header(f);
        QVERIFY2(!h.isEmpty() && h[0].size() > 10 && h[0].size() < 80, qPrintable(f));
        if (f.endsWith(QLatin1String("_input.yaml"))) continue;
        QVERIFY2(h.contains(QStringLiteral("Try:")), qPrintable(f));
    }
}

// SPEC §8: R, R, S, S, S; at tick 4 `c` is not ticked and keeps S.
void TestExamples::latch() {
    auto b = build(QStringLiteral("latch.yaml"));
    VERIFY_RUNNABLE(b);
    const auto h = histories(*b, {"example", "c", "_example_mask"}, 5);
    QCOMPARE(h.at("example"), std::string("RRSSS"));
    QCOMPARE(h.at("c"), std::string("RRSSS")); // x = 2 at tick 4 would make it fail
    QCOMPARE(h.at("_example_mask"), std::string("RRRSS"));
}

void TestExamples::sequenceStar() {
    auto b = build(QStringLiteral("sequence_star.yaml"));
    VERIFY_RUNNABLE(b);
    const auto h = histories(*b, {"mission", "take_off", "fly_to_goal", "land"}, 5);
    QCOMPARE(h.at("take_off"), std::string("RSSSS")); // altitude 0 at tick 3: not ticked again
    QCOMPARE(h.at("fly_to_goal"), std::string("URRSS"));
    QCOMPARE(h.at("mission"), std::string("RRRSS"));
    QCOMPARE(valueAfter(*b, "landed", 4), 1.0);
    // The header's comparison: as a plain sequence, take_off runs again and the mission never succeeds.
    QFile f(QString::fromStdString(examplePath(QStringLiteral("sequence_star.yaml"))));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const std::string plain = f.readAll().replace("type: t/sequence_star", "type: sequence").toStdString();
    const auto p = histories(*mustBuild(plain), {"mission", "take_off"}, 5);
    QCOMPARE(p.at("take_off"), std::string("RSRRR"));
    QCOMPARE(p.at("mission"), std::string("RRRRR"));
}

void TestExamples::robotFetchWithItsSamplesFile() {
    auto b = build(QStringLiteral("robot_fetch.yaml"), QStringLiteral("robot_fetch_input.yaml"));
    VERIFY_RUNNABLE(b);
    QVERIFY2(b->diags.empty(), b->diags.formatAll().c_str());
    QCOMPARE(b->tree.nodes[b->tree.root].name, std::string("main")); // common.root_child
    QCOMPARE(b->program.samples.size(), std::size_t(7));
    const auto h = histories(*b, {"main", "on_start", "to_shelf", "pick", "to_home"}, 7);
    QCOMPARE(h.at("main"), std::string("RRRRRRS"));
    QCOMPARE(h.at("on_start"), std::string("RSSSSSS"));
    QCOMPARE(h.at("to_shelf"), std::string("URRSSSS")); // at_shelf is 0 again at tick 5: still S
    QCOMPARE(h.at("pick"), std::string("UUURSSS"));
    QCOMPARE(h.at("to_home"), std::string("UUUURRS"));
    QCOMPARE(valueAfter(*b, "cmd_move", 2), 1.0); // SHELF
    QCOMPARE(valueAfter(*b, "cmd_grip", 4), 1.0);
    QCOMPARE(valueAfter(*b, "delivered", 6), 0.0);
    QCOMPARE(valueAfter(*b, "delivered", 7), 1.0);
    // Without the samples file nothing starts.
    auto alone = build(QStringLiteral("robot_fetch.yaml"));
    VERIFY_RUNNABLE(alone);
    QCOMPARE(histories(*alone, {"main"}, 3).at("main"), std::string("RRR"));
}

void TestExamples::deliveryOnJavaScript() {
    auto b = build(QStringLiteral("delivery_js.yaml"));
    VERIFY_RUNNABLE(b);
    QVERIFY(b->program.memory == MemoryKind::JavaScript);
    const auto h = histories(*b, {"mission", "to_shelf", "to_desk", "to_door"}, 8);
    QCOMPARE(h.at("to_shelf"), std::string("RRSSSSSS"));
    QCOMPARE(h.at("to_desk"), std::string("UURRRSSS"));
    QCOMPARE(h.at("mission"), std::string("RRRRRRSS"));
}

void TestExamples::patrolImportsTheLibrary() {
    auto b = build(QStringLiteral("patrol.yaml"));
    VERIFY_RUNNABLE(b);
    QVERIFY2(b->diags.empty(), b->diags.formatAll().c_str());
    const auto h = histories(*b, {"patrol", "to_a", "to_b", "to_c", "_to_b_stay"}, 4);
    QCOMPARE(h.at("patrol"), std::string("RRRS"));
    QCOMPARE(h.at("to_a"), std::string("SSSS"));
    QCOMPARE(h.at("to_b"), std::string("RRSS"));
    QCOMPARE(h.at("_to_b_stay"), std::string("RRSS")); // a `wait` inside the `visit`
    QCOMPARE(h.at("to_c"), std::string("UURS"));
    QCOMPARE(valueAfter(*b, "position", 3), 3.0);
    QCOMPARE(valueAfter(*b, "__to_b_stay_waited", 2), 2.0);
    // With the battery low, `when` fails and `round` is not ticked.
    QFile f(QString::fromStdString(examplePath(QStringLiteral("patrol.yaml"))));
    QVERIFY(f.open(QIODevice::ReadOnly));
    BuildOptions opt;
    auto low = buildFromText(f.readAll().replace("battery: 100", "battery: 10").toStdString(),
                             examplePath(QStringLiteral("patrol.yaml")), opt);
    VERIFY_RUNNABLE(low);
    const auto l = histories(*low, {"patrol", "round"}, 1);
    QCOMPARE(l.at("patrol"), std::string("F"));
    QCOMPARE(l.at("round"), std::string("U"));
}

void TestExamples::libraryHasOnlyTemplates() {
    auto b = build(QStringLiteral("skills_library.yaml"));
    QVERIFY2(!b->diags.hasErrors() && b->diags.empty(), b->diags.formatAll().c_str());
    QVERIFY(b->tree.nodes.empty());
}

// The header says: "N. line L: ..." for each error, "(a warning ...)" for the warning.
void TestExamples::errorsAreWhereTheHeaderSays() {
    const QStringList h = header(QStringLiteral("errors.yaml"));
    static const QRegularExpression item(QStringLiteral(R"(^\d\. line (\d+)( \(a warning)?)"));
    std::multiset<std::pair<int, bool>> claimed; // line, is a warning
    for (const QString& l : h)
        if (const auto m = item.match(l); m.hasMatch())
            claimed.insert({m.captured(1).toInt(), !m.captured(2).isEmpty()});
    QCOMPARE(claimed.size(), std::size_t(5));

    auto b = build(QStringLiteral("errors.yaml"));
    QVERIFY(!b->runnable());
    std::multiset<std::pair<int, bool>> found;
    for (const Diagnostic& d : b->diags.all()) found.insert({d.loc.line, d.severity == Severity::Warning});
    QCOMPARE(found, claimed);
    QCOMPARE(b->diags.errorCount(), 4);
    // The tree is still there to draw: every node but the two templated nodes that could not expand.
    for (const char* n : {"main", "check", "is_open", "close_door"})
        QVERIFY2(b->tree.find(n) >= 0, n);
}

// Each `treeplate-cli ...` in a header, run as written from the examples folder.
void TestExamples::headerCommandsRun_data() {
    QTest::addColumn<QString>("command");
    QTest::addColumn<int>("exitCode");
    static const QRegularExpression cmd(QStringLiteral(R"(treeplate-cli ([^)]*?)\)?\.?$)"));
    int n = 0;
    for (const QString& f :
         QDir(examplesDir()).entryList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name))
        for (const QString& l : header(f))
            if (const auto m = cmd.match(l); m.hasMatch()) {
                QTest::newRow(qPrintable(f)) << m.captured(1) << (f == QLatin1String("errors.yaml") ? 1 : 0);
                ++n;
            }
    QVERIFY(n >= 7);
}

void TestExamples::headerCommandsRun() {
    QFETCH(QString, command);
    QFETCH(int, exitCode);
    QProcess p;
    p.setWorkingDirectory(examplesDir());
    p.start(QStringLiteral(TREEPLATE_CLI), command.split(QLatin1Char(' '), Qt::SkipEmptyParts));
    QVERIFY(p.waitForFinished(60000));
    const QByteArray out = p.readAllStandardOutput() + p.readAllStandardError();
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == exitCode, out.constData());
    QVERIFY(!out.isEmpty());
    if (command.startsWith(QLatin1String("run ")))
        QVERIFY2(!out.contains(": error:") && !out.contains(": warning:"), out.constData());
}

QTEST_APPLESS_MAIN(TestExamples)
#include "test_examples.moc"
