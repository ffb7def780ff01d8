// treeplate-cli as a user runs it: help texts, run in its three formats, validate, expand (whose output
// runs like the original), dot, format, rename and delete (patches of the text), and the exit codes and
// messages of bad command lines.
#include <QtTest>
#include <yaml-cpp/yaml.h>

#include <QDir>
#include <QDirIterator>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <sys/resource.h>

namespace {

struct Result {
    int code = -1;
    QByteArray out;
    QByteArray err;
    bool finished = false;
};

Result finish(QProcess& p) {
    p.start();
    Result r;
    if (!p.waitForStarted(30'000)) return r;
    r.finished = p.waitForFinished(120'000);
    if (!r.finished) {
        p.kill();
        p.waitForFinished(5'000);
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

Result cli(const QStringList& args) {
    QProcess p;
    p.setProgram(QStringLiteral(TREEPLATE_CLI));
    p.setArguments(args);
    return finish(p);
}

QString resource(const QString& relative) {
    return QStringLiteral(TREEPLATE_RESOURCES) + QLatin1Char('/') + relative;
}

QString latch() {
    return resource(QStringLiteral("examples/latch.yaml"));
}

// The CLI with its address space limited to `limit` bytes, so that a run whose memory grows without bound
// fails (out of memory) in a second instead of taking the machine; standard output goes to `outFile`
// (QProcess would keep it all) unless that is empty.
Result cliLimited(const QStringList& args, rlim_t limit, const QString& outFile = {}) {
    QProcess p;
    p.setProgram(QStringLiteral(TREEPLATE_CLI));
    p.setArguments(args);
    p.setChildProcessModifier([limit] {
        const rlimit r{limit, limit};
        setrlimit(RLIMIT_AS, &r);
    });
    if (!outFile.isEmpty()) p.setStandardOutputFile(outFile);
    return finish(p);
}

// 64 MB: the CLI itself needs under 32 MB of address space; before issue 11 every case below needed more.
constexpr rlim_t kSmallMemory = rlim_t(64) << 20;

// Whether the CLI starts at all within kSmallMemory (a sanitizer build reserves terabytes and cannot).
bool smallMemoryWorks() {
    const Result r = cliLimited({"validate", latch()}, kSmallMemory);
    return r.finished && r.code == 0;
}

// `count` samples cycling through the latch's five values (SPEC §8: the root is R, R, S, S, S over them).
QByteArray latchSamples(int count) {
    static const char* const x[] = {"0", "0", "1", "2", "0"};
    QByteArray text = "samples:\n";
    text.reserve(count * 9 + 16);
    for (int i = 0; i < count; ++i) text += QByteArray("- {x: ") + x[i % 5] + "}\n";
    return text;
}

QString describe(const Result& r) {
    return QStringLiteral("exit %1\n--- stdout\n%2\n--- stderr\n%3")
        .arg(r.code)
        .arg(QString::fromUtf8(r.out), QString::fromUtf8(r.err));
}

QStringList outLines(const Result& r) {
    return QString::fromUtf8(r.out).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

bool writeFile(const QString& path, const QByteArray& data) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    return f.write(data) == data.size();
}

QByteArray readFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.readAll();
}

// The `tick N: ROOT = STATE` lines of text output, as N -> STATE.
QList<QPair<int, QString>> rootStates(const Result& r) {
    static const QRegularExpression re(
        QStringLiteral(R"(^tick (\d+): (\S+) = (RUNNING|SUCCESS|FAILURE|UNDEFINED)\b)"));
    QList<QPair<int, QString>> out;
    for (const QString& l : outLines(r)) {
        QRegularExpressionMatch m = re.match(l);
        if (m.hasMatch()) out.append({m.captured(1).toInt(), m.captured(3)});
    }
    return out;
}

int countDotNodes(const QByteArray& dot) {
    static const QRegularExpression re(QStringLiteral(R"(^\s*n\d+ \[label=)"),
                                       QRegularExpression::MultilineOption);
    int n = 0;
    for (auto it = re.globalMatch(QString::fromUtf8(dot)); it.hasNext(); it.next()) ++n;
    return n;
}

} // namespace

#define RUN_OK(var, ...)                                                                                     \
    const Result var = cli(__VA_ARGS__);                                                                     \
    QVERIFY2(var.finished&& var.code == 0, qPrintable(describe(var)))

class TestCli : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase();
    void help_data();
    void help();
    void commandHelp_data();
    void commandHelp();
    void runLatchText();
    void runStates();
    void runTicks();
    void runJsonl();
    void runYaml();
    void runWithSamplesFile();
    void runRejectsInputFile();
    void validateExamples_data();
    void validateExamples();
    void validateBrokenFile();
    void dotOfACycleDoesNotCrash();
    void validateStrict();
    void validateDirectory();
    void expandRoundTrip_data();
    void expandRoundTrip();
    void expandToFile();
    void dot();
    void dotStatesAt();
    void badArguments_data();
    void badArguments();
    void validateSaysWhichMemory();
    void runJavaScriptValues();
    void runReportsEvaluationErrors();
    void javaScriptSyntaxErrorIsLocated();
    void formatRewritesAndChecks();
    void renameChangesOnlyTheNamesLines();
    void deleteRemovesOnlyTheNodesLines();
    void deleteKeepChildren();
    void deleteToOutputLeavesFileAlone();
    void deleteRefused();
    void deleteThatIsNoPatchSaysSo();
    // Issue 11: hostile and huge input
    void validateChecksSampleValuesAsRunDoes();
    void hugeSamplesFileInSmallMemory();
    void longRunsInSmallMemory();
    void tickCountsUpTo10e18();
    void outOfMemoryIsAClearMessage();
    void bigInputRestartKeepsArgumentsAndResults();
};

void TestCli::initTestCase() {
    QVERIFY2(QFileInfo(QStringLiteral(TREEPLATE_CLI)).isExecutable(), TREEPLATE_CLI);
    QVERIFY(QFileInfo::exists(latch()));
}

void TestCli::help_data() {
    QTest::addColumn<QString>("arg");
    QTest::newRow("--help") << "--help";
    QTest::newRow("-h") << "-h";
    QTest::newRow("help") << "help";
}

void TestCli::help() {
    QFETCH(QString, arg);
    RUN_OK(r, {arg});
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.startsWith(QStringLiteral("Usage: treeplate-cli COMMAND FILE")), qPrintable(out));
    for (const char* cmd : {"validate FILE", "expand FILE", "run FILE", "dot FILE", "format FILE",
                            "rename FILE", "delete FILE"})
        QVERIFY2(out.contains(QLatin1String(cmd)), cmd);
    QVERIFY(out.contains(QStringLiteral("--help")));
    // Every exit status the CLI uses is listed.
    for (const char* status : {"0 success", "1 the file has errors", "2 bad command line", "3 out of memory",
                               "4 an unexpected failure"})
        QVERIFY2(out.simplified().contains(QLatin1String(status)), status);
    QVERIFY(r.err.isEmpty());
}

void TestCli::commandHelp_data() {
    QTest::addColumn<QString>("command");
    QTest::addColumn<QStringList>("options");
    QTest::newRow("validate") << "validate" << QStringList{"--strict", "--samples"};
    QTest::newRow("expand") << "expand" << QStringList{"-o", "--output", "--strict"};
    QTest::newRow("run") << "run" << QStringList{"--samples", "--ticks", "--format", "text",
                                                 "yaml",      "jsonl",   "--states", "--strict"};
    QTest::newRow("dot") << "dot"
                         << QStringList{"--expanded", "--states-at", "--positions", "-o", "--output"};
    QTest::newRow("delete") << "delete" << QStringList{"--keep-children", "-o", "--output"};
}

void TestCli::commandHelp() {
    QFETCH(QString, command);
    QFETCH(QStringList, options);
    // `COMMAND --help`, and --help after a FILE: both print the command's help, and nothing runs.
    for (const QStringList& args : {QStringList{command, "--help"}, QStringList{command, latch(), "-h"}}) {
        RUN_OK(r, args);
        const QString out = QString::fromUtf8(r.out);
        QVERIFY2(out.startsWith(QStringLiteral("Usage: treeplate-cli ") + command + " FILE"),
                 qPrintable(out));
        for (const QString& o : options) QVERIFY2(out.contains(o), qPrintable(command + ": " + o));
        QVERIFY(!out.contains(QStringLiteral("tick 1:")));
        QVERIFY(r.err.isEmpty());
    }
}

// SPEC §8: the latch's root is R, R, S, S, S over the five samples.
void TestCli::runLatchText() {
    RUN_OK(r, {"run", latch()});
    const auto states = rootStates(r);
    QCOMPARE(states.size(), 5);
    const QStringList expected{"RUNNING", "RUNNING", "SUCCESS", "SUCCESS", "SUCCESS"};
    for (int i = 0; i < 5; ++i) {
        QCOMPARE(states[i].first, i + 1);
        QCOMPARE(states[i].second, expected[i]);
    }
    const QStringList lines = outLines(r);
    QCOMPARE(lines.size(), 5);
    QVERIFY2(lines[0].startsWith(QStringLiteral("tick 1: example = RUNNING")), qPrintable(lines[0]));
    // Changed variables: x is 0 at the start, so the samples change it in ticks 3, 4 and 5 only.
    QVERIFY(!lines[0].contains(QLatin1Char('|')));
    QVERIFY(!lines[1].contains(QLatin1Char('|')));
    QVERIFY2(lines[2].endsWith(QStringLiteral("| x=1")), qPrintable(lines[2]));
    QVERIFY2(lines[3].endsWith(QStringLiteral("| x=2")), qPrintable(lines[3]));
    QVERIFY2(lines[4].endsWith(QStringLiteral("| x=0")), qPrintable(lines[4]));
}

void TestCli::runStates() {
    RUN_OK(r, {"run", latch(), "--states"});
    const QStringList lines = outLines(r);
    QCOMPARE(lines.size(), 10);
    // Per tick: (example, _example_mask, c). Tick 4: the mask returns S and c is not ticked, so it stays S.
    const QStringList expected{"example=R _example_mask=R c=R", "example=R _example_mask=R c=R",
                               "example=S _example_mask=R c=S", "example=S _example_mask=S c=S",
                               "example=S _example_mask=S c=S"};
    for (int i = 0; i < 5; ++i) {
        QVERIFY2(lines[2 * i].startsWith(QStringLiteral("tick %1: ").arg(i + 1)), qPrintable(lines[2 * i]));
        QCOMPARE(lines[2 * i + 1], QStringLiteral("  states: ") + expected[i]);
    }
}

void TestCli::runTicks() {
    {
        RUN_OK(r, {"run", latch(), "--ticks", "2"});
        const auto states = rootStates(r);
        QCOMPARE(states.size(), 2);
        QCOMPARE(outLines(r).size(), 2);
        QCOMPARE(states[1].first, 2);
        QCOMPARE(states[1].second, QStringLiteral("RUNNING"));
    }
    {
        // Past the samples the tree keeps ticking; the latch stays S.
        RUN_OK(r, {"run", latch(), "--ticks", "8"});
        const auto states = rootStates(r);
        QCOMPARE(states.size(), 8);
        QCOMPARE(states[7].first, 8);
        QCOMPARE(states[7].second, QStringLiteral("SUCCESS"));
        QVERIFY(!outLines(r)[7].contains(QLatin1Char('|'))); // no sample, nothing changes
    }
    {
        RUN_OK(r, {"run", latch(), "--ticks", "0"});
        QVERIFY(r.out.isEmpty());
    }
}

void TestCli::runJsonl() {
    RUN_OK(r, {"run", latch(), "--format", "jsonl"});
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 5);
    const QStringList roots{"RUNNING", "RUNNING", "SUCCESS", "SUCCESS", "SUCCESS"};
    for (int i = 0; i < 5; ++i) {
        QJsonParseError err;
        const QJsonDocument doc = QJsonDocument::fromJson(lines[i], &err);
        QVERIFY2(err.error == QJsonParseError::NoError, qPrintable(err.errorString() + ": " + lines[i]));
        QVERIFY(doc.isObject());
        const QJsonObject o = doc.object();
        QVERIFY(o.contains("tick") && o.contains("root") && o.contains("changed"));
        QCOMPARE(o.value("tick").toInt(), i + 1);
        QCOMPARE(o.value("root").toString(), roots[i]);
        QVERIFY(o.value("changed").isObject());
        QVERIFY(!o.contains("states"));
    }
    QVERIFY(QJsonDocument::fromJson(lines[0]).object().value("changed").toObject().isEmpty());
    QCOMPARE(QJsonDocument::fromJson(lines[3]).object().value("changed").toObject().value("x").toDouble(),
             2.0);

    RUN_OK(s, {"run", latch(), "--format", "jsonl", "--states"});
    const QList<QByteArray> withStates = s.out.trimmed().split('\n');
    QCOMPARE(withStates.size(), 5);
    const QJsonObject tick4 = QJsonDocument::fromJson(withStates[3]).object();
    const QJsonObject states = tick4.value("states").toObject();
    QCOMPARE(states.size(), 3);
    QCOMPARE(states.value("example").toString(), QStringLiteral("S"));
    QCOMPARE(states.value("_example_mask").toString(), QStringLiteral("S"));
    QCOMPARE(states.value("c").toString(), QStringLiteral("S"));
}

void TestCli::runYaml() {
    RUN_OK(r, {"run", latch(), "--format", "yaml", "--states"});
    YAML::Node doc;
    try {
        doc = YAML::Load(r.out.toStdString());
    } catch (const YAML::Exception& e) {
        QFAIL(qPrintable(QString::fromStdString(e.what()) + "\n" + describe(r)));
    }
    QVERIFY(doc.IsSequence());
    QCOMPARE(doc.size(), std::size_t(5));
    const char* roots[] = {"RUNNING", "RUNNING", "SUCCESS", "SUCCESS", "SUCCESS"};
    for (std::size_t i = 0; i < 5; ++i) {
        const YAML::Node t = doc[i];
        QVERIFY(t.IsMap());
        QCOMPARE(t["tick"].as<int>(), int(i + 1));
        QCOMPARE(QString::fromStdString(t["root"].as<std::string>()), QString(roots[i]));
        QVERIFY(t["changed"].IsMap());
        QVERIFY(t["states"].IsMap());
        QCOMPARE(t["states"].size(), std::size_t(3));
    }
    QCOMPARE(doc[0]["changed"].size(), std::size_t(0));
    QCOMPARE(doc[2]["changed"]["x"].as<double>(), 1.0);
    QCOMPARE(QString::fromStdString(doc[3]["states"]["_example_mask"].as<std::string>()),
             QStringLiteral("S"));
    QCOMPARE(QString::fromStdString(doc[2]["states"]["_example_mask"].as<std::string>()),
             QStringLiteral("R"));

    // Without --states there is no `states` key.
    RUN_OK(plain, {"run", latch(), "--format", "yaml"});
    const YAML::Node p = YAML::Load(plain.out.toStdString());
    QVERIFY(p.IsSequence());
    QCOMPARE(p.size(), std::size_t(5));
    QVERIFY(!p[0]["states"]);
}

// ABTM-1's flight test with its separate input file: tick 1 start_tree=1 (nothing yet), tick 2 start_tree=-1
// makes on_start_tree fail, and with it the sequence and the parallel root.
void TestCli::runWithSamplesFile() {
    const QString tree = resource(QStringLiteral("../../shared/examples/abtm/flight_test.yaml"));
    const QString input = resource(QStringLiteral("../../shared/examples/abtm/flight_input.yaml"));
    RUN_OK(r, {"run", tree, "--samples", input, "--states"});
    const auto states = rootStates(r);
    QCOMPARE(states.size(), 2);
    QCOMPARE(states[0].second, QStringLiteral("RUNNING"));
    QCOMPARE(states[1].second, QStringLiteral("FAILURE"));
    const QStringList lines = outLines(r);
    QCOMPARE(lines.size(), 4);
    QVERIFY2(lines[0].startsWith(QStringLiteral("tick 1: main = RUNNING  |")), qPrintable(lines[0]));
    QVERIFY2(lines[0].contains(QStringLiteral("start_tree=1")), qPrintable(lines[0]));
    QVERIFY2(lines[2].contains(QStringLiteral("start_tree=-1")), qPrintable(lines[2]));
    QVERIFY2(lines[3].contains(QStringLiteral(" on_start_tree=F ")), qPrintable(lines[3]));
    QVERIFY2(lines[3].contains(QStringLiteral(" main_sequence=F ")), qPrintable(lines[3]));

    // Without the input file: no samples, one tick.
    RUN_OK(one, {"run", tree});
    QCOMPARE(rootStates(one).size(), 1);
}

void TestCli::runRejectsInputFile() {
    const Result r = cli({"run", resource(QStringLiteral("../../shared/examples/abtm/flight_input.yaml"))});
    QVERIFY(r.finished);
    QCOMPARE(r.code, 1);
    QVERIFY(r.out.isEmpty());
    QVERIFY2(r.err.contains("--samples"), qPrintable(describe(r)));
}

void TestCli::validateExamples_data() {
    QTest::addColumn<QString>("file");
    QDirIterator it(resource(QStringLiteral("examples")), {"*.yaml"}, QDir::Files,
                    QDirIterator::Subdirectories);
    QStringList files;
    while (it.hasNext()) files << it.next();
    files.sort();
    for (const QString& f : files)
        if (!f.endsWith(QLatin1String("/errors.yaml"))) // wrong on purpose: test_examples checks its errors
            QTest::newRow(qPrintable(QDir(resource("examples")).relativeFilePath(f))) << f;
}

void TestCli::validateExamples() {
    QFETCH(QString, file);
    RUN_OK(r, {"validate", file});
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(!out.contains(QStringLiteral(": error: ")), qPrintable(out));
    QVERIFY2(out.contains(file + QStringLiteral(": 0 errors")), qPrintable(out));
    QVERIFY(out.endsWith(QLatin1Char('\n')));
}

void TestCli::dotOfACycleDoesNotCrash() {
    // A templated node passing itself (or two passing each other) as the child: an error, drawn, no crash.
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("cycle.yaml"));
    for (const QByteArray& contents :
         {QByteArray("nodes:\n  root: {type: sequence, children: [x]}\n  x: {type: t/latch, child: x}\n"),
          QByteArray("nodes:\n  root: {type: sequence, children: [a]}\n  a: {type: t/latch, child: b}\n"
                     "  b: {type: t/latch, child: a}\n")}) {
        QVERIFY(writeFile(file, contents));
        const Result r = cli({"dot", file});
        QVERIFY(r.finished);
        QVERIFY2(r.code >= 0 && r.out.startsWith("digraph"), qPrintable(describe(r)));
        QVERIFY2(r.err.contains("has two parents"), qPrintable(describe(r)));
    }
}

void TestCli::validateBrokenFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("broken.yaml"));
    // (contents, the first line printed after the file name)
    const QList<QPair<QByteArray, QString>> broken = {
        {"nodes:\n  r: {type: sequence, children: [a, ghost]}\n  a: {type: action, assign: {v: 1}}\n",
         ":2:37: error: child `ghost` of `r` does not exist"},
        {"nodes:\n  r: {type: sequence, children: [a]}\n  a: {type: condition, S: x = = 1, R: default}\n",
         ":3:31: error: expected an operand after `=`, found `=` in `x = = 1`"},
        {"nodes:\n  a: {type: action\n  b: 1\n", ":3:4: error: YAML syntax error"},
        {"just a scalar\n", ":1:1: error: the top level must be a map"},
    };
    static const QRegularExpression shape(QStringLiteral(R"(^.+:\d+:\d+: (error|warning): .+$)"));
    for (const auto& [contents, first] : broken) {
        QVERIFY(writeFile(file, contents));
        const Result r = cli({"validate", file});
        QVERIFY(r.finished);
        QVERIFY2(r.code == 1, qPrintable(describe(r)));
        const QStringList lines = outLines(r);
        QVERIFY2(lines.size() >= 2, qPrintable(describe(r)));
        QVERIFY2(lines[0].startsWith(file + first), qPrintable(describe(r)));
        // Every line but the last two is `file:line:col: severity: message`; then the memory it runs on;
        // the summary counts the errors.
        for (qsizetype i = 0; i + 2 < lines.size(); ++i)
            QVERIFY2(shape.match(lines[i]).hasMatch(), qPrintable(lines[i]));
        if (lines.size() >= 3)
            QVERIFY2(lines[lines.size() - 2].startsWith(file + QStringLiteral(": runs on ")),
                     qPrintable(describe(r)));
        const qsizetype located = lines.size() >= 3 ? lines.size() - 2 : lines.size() - 1;
        QVERIFY2(lines.last().startsWith(file + QStringLiteral(": %1 error").arg(located)),
                 qPrintable(describe(r)));
    }
}

void TestCli::validateStrict() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("undeclared.yaml"));
    QVERIFY(writeFile(file, "nodes:\n  c: {type: condition, S: zz > 1, R: default}\n"));
    const QString where = file + QStringLiteral(":2:27: ");
    RUN_OK(loose, {"validate", file});
    QVERIFY2(loose.out.startsWith((where + "warning: variable `zz`").toUtf8()), qPrintable(describe(loose)));
    const Result strict = cli({"validate", file, "--strict"});
    QCOMPARE(strict.code, 1);
    QVERIFY2(strict.out.startsWith((where + "error: variable `zz`").toUtf8()), qPrintable(describe(strict)));
    // run refuses the strict build and says why.
    const Result run = cli({"run", "--strict", file});
    QCOMPARE(run.code, 1);
    QVERIFY(run.out.isEmpty());
    QVERIFY2(run.err.contains((where + "error: variable `zz`").toUtf8()), qPrintable(describe(run)));
}

// A directory is not a tree file: validate fails, and should say so rather than call it empty.
void TestCli::validateDirectory() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Result r = cli({"validate", dir.path()});
    QVERIFY(r.finished);
    QCOMPARE(r.code, 1);
    QVERIFY2(!r.out.contains("the file is empty") && !r.err.contains("the file is empty"),
             qPrintable(describe(r)));
}

void TestCli::expandRoundTrip_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("templated");
    QTest::newRow("latch") << resource(QStringLiteral("examples/latch.yaml")) << 1;
    QTest::newRow("sequence_star") << resource(QStringLiteral("examples/sequence_star.yaml")) << 4;
    QTest::newRow("test_template_parser")
        << resource(QStringLiteral("../../shared/examples/abtm/test_template_parser.yaml")) << 3;
    QTest::newRow("flight_test") << resource(QStringLiteral("../../shared/examples/abtm/flight_test.yaml"))
                                 << 0;
}

void TestCli::expandRoundTrip() {
    QFETCH(QString, file);
    QFETCH(int, templated);
    RUN_OK(exp, {"expand", file});
    QVERIFY(!exp.out.isEmpty());
    QVERIFY2(!exp.out.contains("templates:") && !exp.out.contains("type: t/"), exp.out.constData());

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString expanded = dir.filePath(QStringLiteral("expanded.yaml"));
    QVERIFY(writeFile(expanded, exp.out));

    // It loads again: no errors, the same number of nodes, no templated nodes.
    RUN_OK(orig, {"validate", file});
    RUN_OK(again, {"validate", expanded});
    static const QRegularExpression counts(QStringLiteral(R"((\d+) nodes, (\d+) templated nodes)"));
    const QRegularExpressionMatch a = counts.match(QString::fromUtf8(orig.out));
    const QRegularExpressionMatch b = counts.match(QString::fromUtf8(again.out));
    QVERIFY2(a.hasMatch() && b.hasMatch(), qPrintable(describe(orig) + describe(again)));
    QCOMPARE(a.captured(2).toInt(), templated);
    QCOMPARE(b.captured(1), a.captured(1));
    QCOMPARE(b.captured(2).toInt(), 0);

    // It runs the same, node for node, in every format.
    for (const QStringList& extra : {QStringList{"--states"}, QStringList{"--states", "--ticks", "12"},
                                     QStringList{"--format", "jsonl", "--states"}}) {
        RUN_OK(r1, QStringList{"run", file} + extra);
        RUN_OK(r2, QStringList{"run", expanded} + extra);
        QVERIFY(!r1.out.isEmpty());
        QCOMPARE(r2.out, r1.out);
    }

    // Expanding the expanded file changes nothing.
    RUN_OK(twice, {"expand", expanded});
    QCOMPARE(twice.out, exp.out);
}

void TestCli::expandToFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = resource(QStringLiteral("examples/sequence_star.yaml"));
    RUN_OK(plain, {"expand", file});
    for (const QString& opt : {QStringLiteral("-o"), QStringLiteral("--output")}) {
        const QString out = dir.filePath(QStringLiteral("out") + opt + ".yaml");
        QVERIFY(!QFileInfo::exists(out));
        RUN_OK(r, {"expand", file, opt, out});
        QVERIFY(r.out.isEmpty());
        QVERIFY(QFileInfo::exists(out));
        QCOMPARE(readFile(out), plain.out);
    }
    // Overwrites an existing file, leaving no temporary next to it.
    const QString out = dir.filePath(QStringLiteral("existing.yaml"));
    QVERIFY(writeFile(out, "old contents\n"));
    RUN_OK(r, {"expand", "-o", out, file});
    QCOMPARE(readFile(out), plain.out);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 3);

    // A place that cannot be written: exit 1, a message, nothing on stdout.
    const Result bad = cli({"expand", file, "-o", dir.filePath(QStringLiteral("no/such/dir/x.yaml"))});
    QCOMPARE(bad.code, 1);
    QVERIFY(bad.out.isEmpty());
    QVERIFY(bad.err.contains("cannot write"));
}

void TestCli::dot() {
    for (const QString& name : {QStringLiteral("latch"), QStringLiteral("sequence_star")}) {
        const QString file = resource(QStringLiteral("examples/") + name + ".yaml");
        RUN_OK(hidden, {"dot", file});
        RUN_OK(expanded, {"dot", file, "--expanded"});
        QVERIFY2(hidden.out.startsWith("digraph"), hidden.out.constData());
        QVERIFY2(expanded.out.startsWith("digraph"), expanded.out.constData());
        QVERIFY(hidden.out.trimmed().endsWith('}'));
        const int h = countDotNodes(hidden.out);
        const int e = countDotNodes(expanded.out);
        QVERIFY2(h > 0 && e > h,
                 qPrintable(QStringLiteral("%1: hidden %2, expanded %3").arg(name).arg(h).arg(e)));
        QVERIFY(!hidden.out.contains("pos="));
    }
    // Hidden, the latch is one node `<latch>` above `c`; expanded, its members are drawn in place.
    RUN_OK(hidden, {"dot", latch()});
    QCOMPARE(countDotNodes(hidden.out), 2);
    QVERIFY(hidden.out.contains("<latch>"));
    RUN_OK(expanded, {"dot", latch(), "--expanded"});
    QCOMPARE(countDotNodes(expanded.out), 3);
    QVERIFY(expanded.out.contains("_example_mask"));

    RUN_OK(pos, {"dot", latch(), "--positions"});
    QVERIFY(pos.out.contains("pos=\""));

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("tree.dot"));
    RUN_OK(toFile, {"dot", latch(), "-o", out});
    QVERIFY(toFile.out.isEmpty());
    QCOMPARE(readFile(out), hidden.out);
}

void TestCli::dotStatesAt() {
    const QByteArray success = "#33c833";
    RUN_OK(plain, {"dot", latch()});
    QVERIFY(!plain.out.contains(success));
    // After tick 3 the latch and c are S.
    RUN_OK(at3, {"dot", latch(), "--states-at", "3"});
    QVERIFY2(at3.out.startsWith("digraph"), at3.out.constData());
    QVERIFY2(at3.out.contains(success), at3.out.constData());
    // After tick 2 everything is still R: no success colour.
    RUN_OK(at2, {"dot", latch(), "--states-at", "2"});
    QVERIFY2(!at2.out.contains(success), at2.out.constData());
    QVERIFY(at2.out != plain.out);
    // Expanded after tick 4: the mask is S too, so more nodes are green than hidden.
    RUN_OK(exp4, {"dot", latch(), "--expanded", "--states-at", "4"});
    QVERIFY(exp4.out.count(success) > at3.out.count(success));
}

// validate names the memory and the reason, one line, and --memory overrides the document.
void TestCli::validateSaysWhichMemory() {
    RUN_OK(numeric, {"validate", latch()});
    QVERIFY2(numeric.out.contains(": runs on numeric memory: "), qPrintable(describe(numeric)));
    const QString js = resource(QStringLiteral("examples/delivery_js.yaml"));
    RUN_OK(r, {"validate", js});
    QVERIFY2(
        r.out.contains((js + ": runs on JavaScript memory: the document's `memory: javascript` (").toUtf8()),
        qPrintable(describe(r)));
    RUN_OK(forced, {"validate", latch(), "--memory", "javascript"});
    QVERIFY2(forced.out.contains("runs on JavaScript memory: chosen on the command line"),
             qPrintable(describe(forced)));
    const Result bad = cli({"validate", latch(), "--memory", "python"});
    QCOMPARE(bad.code, 2);
    QVERIFY2(bad.err.contains("--memory must be javascript or numeric, not `python`"),
             qPrintable(describe(bad)));
}

// On the JavaScript memory run prints values as JSON, in every format.
void TestCli::runJavaScriptValues() {
    const QString js = resource(QStringLiteral("examples/delivery_js.yaml"));
    RUN_OK(text, {"run", js, "--ticks", "1"});
    QVERIFY2(text.out.startsWith("tick 1: mission = RUNNING  | pose={\"position\":{\"x\":1,"),
             qPrintable(describe(text)));
    QVERIFY2(text.out.contains(" mode=\"moving\" battery=95"), qPrintable(describe(text)));
    RUN_OK(jsonl, {"run", js, "--ticks", "7", "--format", "jsonl"});
    const QList<QByteArray> lines = jsonl.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 7);
    const QJsonObject first = QJsonDocument::fromJson(lines[0]).object();
    QCOMPARE(first.value("changed")
                 .toObject()
                 .value("pose")
                 .toObject()
                 .value("position")
                 .toObject()
                 .value("x")
                 .toDouble(),
             1.0);
    QCOMPARE(first.value("changed").toObject().value("mode").toString(), QStringLiteral("moving"));
    const QJsonObject last = QJsonDocument::fromJson(lines[6]).object();
    QCOMPARE(last.value("root").toString(), QStringLiteral("SUCCESS"));
    QCOMPARE(last.value("changed").toObject().value("log").toArray().first().toString(),
             QStringLiteral("delivered at battery 60"));
}

// A condition that throws does not stop the run: the error names the tick and node, the node is F.
void TestCli::runReportsEvaluationErrors() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("throws.yaml"));
    QVERIFY(writeFile(
        file, "memory: javascript\nvars: {n: 0}\nnodes:\n  root: {type: selector, children: [bad, count]}\n"
              "  bad: {type: condition, expr: \"ghost.x > 1\", true_state: S, false_state: F}\n"
              "  count: {type: action, expr: \"n++\"}\n"));
    RUN_OK(r, {"run", file, "--ticks", "2", "--states"});
    QVERIFY2(r.out.contains("tick 2: root = SUCCESS  | n=2"), qPrintable(describe(r)));
    QVERIFY2(r.out.contains("bad=F"), qPrintable(describe(r)));
    QVERIFY2(r.err.contains((file + ":5:33: error: tick 1: node `bad`: ReferenceError").toUtf8()),
             qPrintable(describe(r)));
    QVERIFY2(r.err.contains("tick 2: node `bad`"), qPrintable(describe(r)));
}

void TestCli::javaScriptSyntaxErrorIsLocated() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("syntax.yaml"));
    QVERIFY(writeFile(file, "memory: javascript\nnodes:\n  a: {type: action, expr: \"y = {a: 1; z = 2\"}\n"));
    const Result r = cli({"validate", file});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.out.startsWith((file + ":3:").toUtf8()) && r.out.contains(": error: SyntaxError"),
             qPrintable(describe(r)));
}

// format: --check fails on a hand-written file and passes after format rewrote it in place; -o writes
// elsewhere.
void TestCli::formatRewritesAndChecks() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("latch.yaml"));
    QVERIFY(QFile::copy(latch(), file));
    const Result check = cli({"format", file, "--check"});
    QCOMPARE(check.code, 1);
    QVERIFY2(check.out.contains("not in the canonical style"), qPrintable(describe(check)));
    const QString copy = dir.filePath(QStringLiteral("copy.yaml"));
    RUN_OK(toCopy, {"format", file, "-o", copy});
    RUN_OK(inPlace, {"format", file});
    QFile a(file), b(copy);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    const QByteArray formatted = a.readAll();
    QCOMPARE(formatted, b.readAll());
    QFile original(latch());
    QVERIFY(original.open(QIODevice::ReadOnly));
    QVERIFY(formatted != original.readAll());                                    // rewritten...
    QVERIFY(formatted.contains("templates:") && formatted.contains("example:")); // ...the same sections
    RUN_OK(again, {"format", file, "--check"});
    // The formatted file runs as the original did.
    RUN_OK(before, {"run", latch()});
    RUN_OK(after, {"run", file});
    QCOMPARE(after.out, before.out);
    QFile broken(dir.filePath(QStringLiteral("broken.yaml")));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("nodes:\n  a: {type: action\n");
    broken.close();
    const Result bad = cli({"format", broken.fileName()});
    QCOMPARE(bad.code, 1);
    QVERIFY2(bad.err.contains("does not read"), qPrintable(describe(bad)));
}

// rename: `diff` of the file shows only the lines that hold the name (issue 10's steps); a refused rename
// says why and leaves the file alone.
void TestCli::renameChangesOnlyTheNamesLines() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("latch.yaml"));
    QVERIFY(QFile::copy(latch(), file));
    QFile f(latch());
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> before = f.readAll().split('\n');
    RUN_OK(r, {"rename", file, "c", "ready"});
    QFile g(file);
    QVERIFY(g.open(QIODevice::ReadOnly));
    const QList<QByteArray> after = g.readAll().split('\n');
    QCOMPARE(after.size(), before.size());
    QStringList changed;
    for (qsizetype i = 0; i < before.size(); ++i)
        if (before[i] != after[i]) changed << QString::fromUtf8(after[i]);
    QCOMPARE(changed, (QStringList{"  example: {type: t/latch, child: ready}",
                                   "  ready: {type: condition, S: x = 1, F: x = 2, R: default}"}));
    QVERIFY(after[0].startsWith("# Latch, the paper's") &&
            after.contains("  latch:                       # remembers the first S or F of its child"));
    RUN_OK(run, {"run", file});
    QVERIFY2(run.out.contains("tick 4: example = SUCCESS"), qPrintable(describe(run)));
    const Result refused = cli({"rename", file, "ready", "example"});
    QCOMPARE(refused.code, 1);
    QVERIFY2(refused.err.contains("cannot rename `ready`"), qPrintable(describe(refused)));
    const Result usage = cli({"rename", file, "ready"});
    QCOMPARE(usage.code, 2);
}

namespace {

// A hand-written file: comments above and beside nodes, a blank line, flow and block styles, quoting.
const QList<QByteArray> kDeliveryLines = {
    "# Deliveries, written by hand: comments, blank lines and both styles.", // 0
    "vars: {battery: 100, done: 0}   # a flow map",
    "",
    "nodes:",
    "  mission: {type: sequence, children: [charge, deliver, report]}", // 4
    "  charge:",
    "    type: condition   # block style",
    "    S: battery > 20",
    "    F: default",
    "    R: default",
    "  # deliver drives, then drops", // 10
    "  deliver: {type: sequence, children: [drive, drop]}",
    "  drive: {type: action, assign: {battery: battery - 10}}",
    "  drop: {type: action, assign: {done: 1}}   # the parcel",
    "",
    "  # report says so", // 15
    "  report: {type: condition, S: 'done = 1', F: default, R: default}",
    "samples: [{battery: 50}, {battery: 10}]",
    "",
};

QByteArray joinLines(const QList<QByteArray>& lines) {
    return lines.join('\n');
}

// kDeliveryLines with line `mission` (4) replaced and lines [from, to) removed.
QByteArray deliveryEdited(const QByteArray& mission, qsizetype from, qsizetype to) {
    QList<QByteArray> lines = kDeliveryLines;
    lines[4] = mission;
    lines.remove(from, to - from);
    return joinLines(lines);
}

} // namespace

// delete: the node, its subtree and the comment lines directly above them go, the parent's children line
// loses the item; every other byte stays (issue 10).
void TestCli::deleteRemovesOnlyTheNodesLines() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("delivery.yaml"));
    QVERIFY(writeFile(file, joinLines(kDeliveryLines)));
    RUN_OK(r, {"delete", file, "deliver"});
    QVERIFY(r.out.isEmpty() && r.err.isEmpty());
    QCOMPARE(readFile(file),
             deliveryEdited("  mission: {type: sequence, children: [charge, report]}", 10, 14));
    RUN_OK(valid, {"validate", file});
    QVERIFY2(valid.out.contains("3 nodes"), qPrintable(describe(valid)));
    // No temporary left beside the file.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"delivery.yaml"});
}

// --keep-children: only the node and its comment go; its children take its place, in order.
void TestCli::deleteKeepChildren() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("delivery.yaml"));
    QVERIFY(writeFile(file, joinLines(kDeliveryLines)));
    RUN_OK(r, {"delete", "--keep-children", file, "deliver"});
    QCOMPARE(readFile(file),
             deliveryEdited("  mission: {type: sequence, children: [charge, drive, drop, report]}", 10, 12));
    RUN_OK(run, {"run", file, "--states"});
    QVERIFY2(run.out.contains("tick 1: mission = SUCCESS  | battery=40 done=1"), qPrintable(describe(run)));
}

// -o writes the result elsewhere ("-": standard output) and leaves FILE as it was.
void TestCli::deleteToOutputLeavesFileAlone() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("delivery.yaml"));
    const QString out = dir.filePath(QStringLiteral("out.yaml"));
    QVERIFY(writeFile(file, joinLines(kDeliveryLines)));
    const QByteArray expected =
        deliveryEdited("  mission: {type: sequence, children: [charge, deliver]}", 15, 17);
    RUN_OK(r, {"delete", file, "report", "-o", out});
    QVERIFY(r.out.isEmpty());
    QCOMPARE(readFile(out), expected);
    QCOMPARE(readFile(file), joinLines(kDeliveryLines));
    RUN_OK(toStdout, {"delete", file, "report", "--output", "-"});
    QCOMPARE(toStdout.out, expected);
    QCOMPARE(readFile(file), joinLines(kDeliveryLines));
}

// `b` is an alias of `a`'s fields: the patch would leave `*A` without its anchor, so the canonical style is
// written, and a note on standard error says so.
void TestCli::deleteThatIsNoPatchSaysSo() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("alias.yaml"));
    QVERIFY(writeFile(file, "nodes:\n  root: {type: sequence, children: [a, b]}\n"
                            "  a: &A {type: condition, S: x = 1, R: default}\n  b: *A\n"));
    RUN_OK(r, {"delete", file, "a"});
    QVERIFY2(r.err.contains(": note: the edit could not be written as a patch"), qPrintable(describe(r)));
    QCOMPARE(readFile(file), QByteArray("nodes:\n  root:\n    type: sequence\n    children: [b]\n  b:\n"
                                        "    type: condition\n    S: x = 1\n    R: default\n"));
}

// A refused delete names the file, the node and the reason (exit 1, FILE untouched); a wrong command line
// exits 2.
void TestCli::deleteRefused() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("delivery.yaml"));
    QVERIFY(writeFile(file, joinLines(kDeliveryLines)));
    const Result ghost = cli({"delete", file, "ghost"});
    QCOMPARE(ghost.code, 1);
    QVERIFY(ghost.out.isEmpty());
    QVERIFY2(ghost.err.startsWith((file + ": error: cannot delete `ghost`: ").toUtf8()),
             qPrintable(describe(ghost)));
    QCOMPARE(readFile(file), joinLines(kDeliveryLines));

    // The latch's `c` is the scalar argument `child: c` of `example`.
    const QString latchCopy = dir.filePath(QStringLiteral("latch.yaml"));
    QVERIFY(QFile::copy(latch(), latchCopy));
    const Result arg = cli({"delete", latchCopy, "c"});
    QCOMPARE(arg.code, 1);
    QVERIFY2(arg.err.startsWith((latchCopy + ": error: cannot delete `c`: ").toUtf8()),
             qPrintable(describe(arg)));
    QVERIFY2(arg.err.contains("example"), qPrintable(describe(arg)));
    QCOMPARE(readFile(latchCopy), readFile(latch()));

    // (arguments, message)
    const QList<QPair<QStringList, QString>> usage = {
        {{"delete"}, "delete needs a FILE"},
        {{"delete", file}, "delete needs FILE NODE"},
        {{"delete", file, "deliver", "drive"}, "unexpected argument `drive`"},
        {{"delete", file, "deliver", "-o"}, "-o needs a value"},
        {{"delete", file, "deliver", "--template"}, "unknown option `--template` for delete"},
        {{"rename", file, "deliver", "--keep-children"}, "unknown option `--keep-children` for rename"},
    };
    for (const auto& [args, message] : usage) {
        const Result r = cli(args);
        QVERIFY2(r.code == 2 && r.out.isEmpty(), qPrintable(describe(r)));
        QVERIFY2(r.err.contains(message.toUtf8()) && r.err.contains("--help"), qPrintable(describe(r)));
    }
    QCOMPARE(readFile(file), joinLines(kDeliveryLines));
}

void TestCli::badArguments_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QString l = latch();
    QTest::newRow("no arguments") << QStringList{} << 2 << "no command given";
    QTest::newRow("unknown command") << QStringList{"frobnicate", l} << 2 << "unknown command `frobnicate`";
    QTest::newRow("unknown command lists delete")
        << QStringList{"frobnicate", l} << 2 << "format, rename or delete)";
    QTest::newRow("unknown option") << QStringList{"run", l, "--bogus"} << 2 << "unknown option `--bogus`";
    QTest::newRow("option of another command")
        << QStringList{"validate", "--states", l} << 2 << "unknown option `--states` for validate";
    QTest::newRow("missing FILE") << QStringList{"run"} << 2 << "run needs a FILE";
    QTest::newRow("missing FILE after options")
        << QStringList{"dot", "--expanded"} << 2 << "dot needs a FILE";
    QTest::newRow("two FILEs") << QStringList{"run", l, l} << 2 << "more than one FILE";
    QTest::newRow("--ticks x") << QStringList{"run", l, "--ticks", "x"} << 2
                               << "--ticks needs a whole number";
    QTest::newRow("--ticks -1") << QStringList{"run", l, "--ticks", "-1"} << 2
                                << "--ticks needs a whole number";
    QTest::newRow("--ticks without value")
        << QStringList{"run", l, "--ticks"} << 2 << "--ticks needs a value";
    QTest::newRow("--format foo") << QStringList{"run", l, "--format", "foo"} << 2
                                  << "--format must be text, yaml or jsonl, not `foo`";
    QTest::newRow("--states-at x") << QStringList{"dot", l, "--states-at", "x"} << 2
                                   << "--states-at needs a tick";
    QTest::newRow("--ticks 10^19") << QStringList{"run", l, "--ticks", "10000000000000000000"} << 2
                                   << "--ticks can be at most 10^18 (1000000000000000000), not `1000";
    QTest::newRow("--ticks of 30 digits")
        << QStringList{"run", l, "--ticks", "123456789012345678901234567890"} << 2
        << "--ticks can be at most";
    QTest::newRow("--states-at 10^18 + 1") << QStringList{"dot", l, "--states-at", "1000000000000000001"} << 2
                                           << "--states-at can be at most 10^18";
    QTest::newRow("-o without value") << QStringList{"expand", l, "-o"} << 2 << "-o needs a value";
    QTest::newRow("missing file") << QStringList{"run", "/no/such/file.yaml"} << 1
                                  << "/no/such/file.yaml: error: no such file";
    QTest::newRow("missing file (validate)")
        << QStringList{"validate", "/no/such/file.yaml"} << 1 << "no such file";
    QTest::newRow("missing samples file")
        << QStringList{"run", l, "--samples", "/no/such/samples.yaml"} << 1 << "/no/such/samples.yaml";
}

void TestCli::badArguments() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, message);
    const Result r = cli(args);
    QVERIFY2(r.finished, "treeplate-cli did not finish");
    QVERIFY2(r.code == code, qPrintable(describe(r)));
    QVERIFY2(r.out.isEmpty(), qPrintable(describe(r)));
    QVERIFY2(QString::fromUtf8(r.err).contains(message), qPrintable(describe(r)));
    // Usage errors point to the help.
    if (code == 2) QVERIFY2(r.err.contains("--help"), qPrintable(describe(r)));
}

// Values of the wrong type are the same located errors in validate as in run: for an input file given to
// validate, and for `validate TREE --samples S.yaml`.
void TestCli::validateChecksSampleValuesAsRunDoes() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString input = dir.filePath(QStringLiteral("input.yaml"));
    QVERIFY(writeFile(input, "samples:\n- {x: abc}\n- {x: [1, 2]}\n- 5\n- {x: 1}\n"));
    const QStringList expected{input + ":2:7: error: sample value of `x` must be a number",
                               input + ":3:7: error: sample value of `x` must be a number",
                               input + ":4:3: error: a sample must be a map {variable: value}"};
    auto errors = [](const QByteArray& text) {
        QStringList out;
        for (const QString& l : QString::fromUtf8(text).split(QLatin1Char('\n')))
            if (l.contains(QStringLiteral(": error: "))) out << l;
        return out;
    };
    const Result run = cli({"run", latch(), "--samples", input});
    QCOMPARE(run.code, 1);
    QCOMPARE(errors(run.err), expected);

    const Result alone = cli({"validate", input});
    QCOMPARE(alone.code, 1);
    QCOMPARE(errors(alone.out), expected);
    QVERIFY2(alone.out.contains(": 3 errors; an input file with 4 samples"), qPrintable(describe(alone)));

    const Result withTree = cli({"validate", latch(), "--samples", input});
    QCOMPARE(withTree.code, 1);
    QCOMPARE(errors(withTree.out), expected);

    // On the JavaScript memory a text and a list are values; a sample that is no map is still an error.
    const Result js = cli({"validate", input, "--memory", "javascript"});
    QCOMPARE(js.code, 1);
    QCOMPARE(errors(js.out), QStringList{expected[2]});

    const Result good = cli({"validate", latch(), "--samples", latch()});
    QVERIFY2(good.code == 0 && good.out.contains(": 0 errors"), qPrintable(describe(good)));
}

// A samples file is compiled as it is read (about 20 bytes a sample, yaml-cpp's own included): 300,000
// samples (2.7 MB) run in 64 MB of address space, where the whole file as a located tree took 190 MB; a
// bad value on its last line is located.
void TestCli::hugeSamplesFileInSmallMemory() {
    if (!smallMemoryWorks()) QSKIP("treeplate-cli does not start within 64 MB of address space");
    constexpr int kSamples = 300000;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString input = dir.filePath(QStringLiteral("input.yaml"));
    const QString out = dir.filePath(QStringLiteral("out.jsonl"));
    QVERIFY(writeFile(input, latchSamples(kSamples)));
    const Result r = cliLimited({"run", latch(), "--samples", input, "--format", "jsonl"}, kSmallMemory, out);
    QVERIFY2(r.finished && r.code == 0, qPrintable(describe(r)));
    const QList<QByteArray> lines = readFile(out).trimmed().split('\n');
    QCOMPARE(lines.size(), kSamples);
    QVERIFY2(lines[2].startsWith(R"({"tick":3,"root":"SUCCESS","changed":{"x":1})"), lines[2].constData());
    QVERIFY2(lines.last().startsWith(R"({"tick":300000,"root":"SUCCESS","changed":{"x":0})"),
             lines.last().constData());

    QVERIFY(writeFile(input, latchSamples(kSamples) + "- {x: one}\n"));
    const Result bad = cliLimited({"validate", latch(), "--samples", input}, kSmallMemory);
    QCOMPARE(bad.code, 1);
    QVERIFY2(
        bad.out.startsWith((input + ":300002:7: error: sample value of `x` must be a number\n").toUtf8()),
        qPrintable(describe(bad)));
    QVERIFY2(bad.out.contains(": 1 error, 0 warnings"), qPrintable(describe(bad)));
}

// run and dot --states-at keep nothing of the ticks they have printed: millions of ticks in 64 MB of address
// space (a trace of 10,000,000 ticks of the latch is 170 MB).
void TestCli::longRunsInSmallMemory() {
    if (!smallMemoryWorks()) QSKIP("treeplate-cli does not start within 64 MB of address space");
    const Result dot = cliLimited({"dot", latch(), "--states-at", "10000000"}, kSmallMemory);
    QVERIFY2(dot.finished && dot.code == 0, qPrintable(describe(dot)));
    QVERIFY2(dot.out.startsWith("digraph") && dot.out.contains("#33c833"), qPrintable(describe(dot)));
    const Result run = cliLimited({"run", latch(), "--ticks", "6000000", "--format", "jsonl"}, kSmallMemory,
                                  QProcess::nullDevice());
    QVERIFY2(run.finished && run.code == 0, qPrintable(describe(run)));
    QVERIFY(run.err.isEmpty());
}

// --ticks takes any count up to 10^18 (beyond it, the message names the limit: see badArguments): a run of
// 10^12 ticks starts, prints, and is stopped here.
void TestCli::tickCountsUpTo10e18() {
    QProcess p;
    p.setProgram(QStringLiteral(TREEPLATE_CLI));
    p.setArguments({"run", latch(), "--ticks", "1000000000000"});
    p.start();
    QVERIFY(p.waitForStarted(30'000));
    QByteArray out;
    while (out.size() < (2 << 20) && p.state() == QProcess::Running && p.waitForReadyRead(30'000))
        out += p.readAllStandardOutput();
    p.kill();
    p.waitForFinished(5'000);
    QVERIFY2(out.size() >= (2 << 20), qPrintable(QString::fromUtf8(p.readAllStandardError())));
    QVERIFY2(
        out.startsWith("tick 1: example = RUNNING\ntick 2: example = RUNNING\ntick 3: example = SUCCESS"),
        out.left(200).constData());
    RUN_OK(zeros, {"run", latch(), "--ticks", "0000000000000000000000002"});
    QCOMPARE(rootStates(zeros).size(), 2);
}

// Running out of memory is a message that names the file and what was being done, with exit status 3: here
// a file whose own `samples:` (read as a located tree, as the app edits it) is too big for 64 MB.
void TestCli::outOfMemoryIsAClearMessage() {
    if (!smallMemoryWorks()) QSKIP("treeplate-cli does not start within 64 MB of address space");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("big.yaml"));
    QVERIFY(writeFile(file, "nodes:\n  c: {type: condition, S: x = 1, R: default}\n" + latchSamples(400000)));
    const Result r = cliLimited({"run", file}, kSmallMemory, QProcess::nullDevice());
    QVERIFY(r.finished);
    QVERIFY2(r.code == 3, qPrintable(describe(r)));
    QVERIFY2(r.err.startsWith((file + ": error: out of memory while reading " + file +
                               ": the input is too big for this machine\n")
                                  .toUtf8()),
             qPrintable(describe(r)));
    QVERIFY(!r.err.contains("internal error"));
}

// A file of 16 MB or more makes the CLI start itself again with glibc's huge pages (app/cli_main.cpp): the
// second start sees the same arguments, prints the same and ends with the same status as a CLI told not to
// restart (GLIBC_TUNABLES names hugetlb), for a tree that runs and for one with a located error.
void TestCli::bigInputRestartKeepsArgumentsAndResults() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string padding = "# " + std::string(16u << 20, 'x') + "\n";
    const QString good = dir.filePath(QStringLiteral("big good.yaml"));
    const QString bad = dir.filePath(QStringLiteral("big-bad.yaml"));
    QVERIFY(writeFile(good, QByteArray::fromStdString(padding) +
                                "vars: {x: 0}\nnodes:\n  c: {type: condition, S: x = 0, F: x = 1}\n"));
    QVERIFY(
        writeFile(bad, QByteArray::fromStdString(padding) + "nodes:\n  c: {type: condition, S: x = = 0}\n"));
    auto withEnv = [](const QStringList& args, const QString& tunables) {
        QProcess p;
        p.setProgram(QStringLiteral(TREEPLATE_CLI));
        p.setArguments(args);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        if (tunables.isEmpty())
            env.remove(QStringLiteral("GLIBC_TUNABLES"));
        else
            env.insert(QStringLiteral("GLIBC_TUNABLES"), tunables);
        p.setProcessEnvironment(env);
        return finish(p);
    };
    for (const QStringList& args : {QStringList{"validate", good}, QStringList{"run", good, "--ticks", "3"},
                                    QStringList{"validate", bad}}) {
        const Result restarted = withEnv(args, {});
        const Result plain = withEnv(args, QStringLiteral("glibc.malloc.hugetlb=0"));
        QVERIFY(restarted.finished && plain.finished);
        QCOMPARE(restarted.code, plain.code);
        QCOMPARE(restarted.out, plain.out);
        QCOMPARE(restarted.err, plain.err);
    }
    const Result v = withEnv({"validate", bad}, {});
    QCOMPARE(v.code, 1);
    QVERIFY2(v.out.contains((bad + ":3:").toUtf8()), v.out.constData());
    const Result r = withEnv({"run", good, "--ticks", "3"}, {});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("tick 3"), r.out.constData());
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
