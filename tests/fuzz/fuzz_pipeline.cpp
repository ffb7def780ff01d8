// A document's text through the whole pipeline: parse, expand templates, compile, run 20 ticks; then the
// round trip of the writer (what `treeplate-cli format` and `expand` write): the written text must read
// back as the same document and be written again as the same bytes. The same for the expanded document.
#include "build.h"
#include "document_io.h"
#include "fuzz_util.h"

namespace {

void checkRoundTrip(const tp::Document& doc, const std::string& path, const char* what) {
    const std::string written = tp::saveDocument(doc);
    tp::Diagnostics diags;
    const std::optional<tp::Document> reread = tp::parseDocument(written, path, diags);
    if (!reread)
        fuzz::fail(what, "the written text does not read as YAML:\n" + written + "\n" + diags.formatAll());
    if (!(*reread == doc))
        fuzz::fail(what, "the written text reads as another document:\n" + written + "\nwritten again:\n" +
                             tp::saveDocument(*reread));
    const std::string again = tp::saveDocument(*reread);
    if (again != written)
        fuzz::fail(what, "the reread document is written as other bytes:\n" + written + "\nagain:\n" + again);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    fuzz::useSmallLimits();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Named in an empty folder of its own; imports are dropped below, so no other file is ever read.
    static const std::string path = (fuzz::scratchDir() / "fuzz.yaml").string();
    tp::Diagnostics diags;
    std::optional<tp::Document> doc = tp::parseDocument(fuzz::text(data, size), path, diags);
    if (!doc) return 0;
    checkRoundTrip(*doc, path, "document round trip");

    // An import or script may name any path (absolute, or found in a folder above): not followed here.
    doc->imports = tp::Value();
    const auto build = tp::buildFromDocument(std::move(*doc));
    fuzz::runTicks(build->program, 20);
    if (!build->diags.hasErrors()) checkRoundTrip(tp::expandedDocument(*build), path, "expanded round trip");
    return 0;
}
