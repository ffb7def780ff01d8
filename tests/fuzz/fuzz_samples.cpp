// A samples file's text, read both ways a run takes one: as the CLI's `--samples` (compiled while it is
// read) and as the app's samples (loadSamplesFile, then compileSamples into a program already compiled),
// each on the numeric and the JavaScript memory, and a few ticks run with them.
#include "build.h"
#include "document_io.h"
#include "fuzz_util.h"

namespace {

// Reads x and y (numbers on either memory, objects on JavaScript) and writes z.
constexpr const char* kTree = R"(nodes:
  main: {type: sequence, children: [check, step]}
  check: {type: condition, S: x = 1, F: y = 2, R: default}
  step: {type: action, assign: {z: z + 1}}
vars: {x: 0, y: 0, z: 0}
)";

const tp::Program& compiled(tp::MemoryKind memory) {
    auto make = [](tp::MemoryKind m) {
        tp::BuildOptions opt;
        opt.memory = m;
        const auto b = tp::buildFromText(kTree, "tree.yaml", opt);
        if (!b->runnable()) fuzz::fail("the fixed tree does not build", b->diags.formatAll());
        return b->program;
    };
    static const tp::Program numeric = make(tp::MemoryKind::Numeric);
    static const tp::Program javascript = make(tp::MemoryKind::JavaScript);
    return memory == tp::MemoryKind::Numeric ? numeric : javascript;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    fuzz::useSmallLimits();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz::scratchFile("samples.yaml", fuzz::text(data, size));
    for (const tp::MemoryKind memory : {tp::MemoryKind::Numeric, tp::MemoryKind::JavaScript}) {
        tp::BuildOptions opt;
        opt.memory = memory;
        opt.samplesFile = path;
        const auto cli = tp::buildFromText(kTree, "tree.yaml", opt);
        fuzz::runTicks(cli->program, 20);

        tp::Diagnostics diags;
        const std::optional<tp::Value> samples = tp::loadSamplesFile(path, diags);
        if (!samples) continue;
        tp::Program app = compiled(memory);
        auto rows = tp::compileSamples(*samples, app, diags);
        app.samples = std::move(rows);
        fuzz::runTicks(app, 20);
    }
    return 0;
}
