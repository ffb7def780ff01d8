// Template argument binding and substitution with a fixed template and fuzzed arguments. The input's lines
// are: the instance's name, its `child`, its scalar argument `x`, then the items of its list argument
// `items` (values reach the expander as they are, without YAML in between). Checked three ways:
// Substitution on the text of `x` itself, expandInstanceOnce, and a whole document that uses the template
// built, compiled and run.
#include "build.h"
#include "document_io.h"
#include "expander.h"
#include "fuzz_util.h"
#include "substitution.h"

#include <set>
#include <vector>

namespace {

// A scalar, a node and a list argument; the list is both spliced and unpacked through `construct`.
constexpr const char* kTemplate = R"(templates:
  probe:
    args:
      required: [child]
      optional: {x: 1, items: []}
      construct:
        wrapped: {from: items, V: "~w_$K"}
    nodes:
      $name: {type: sequence, children: [~check, $child, $wrapped]}
      ~check: {type: condition, S: $x = 1, F: __STATE__$child = FAILURE, R: default}
      ~count_$x: {type: action, assign: {n_$x: n_$x + $x}}
    unpack:
      items:
        nodes:
          ~w_$K: {type: t/latch, child: $V}
    vars: {n_$x: 0}
    children: [$child, $items]
)";

const tp::TemplateDecl& probe() {
    static const tp::TemplateDecl t = [] {
        tp::Diagnostics diags;
        const auto doc = tp::parseDocument(kTemplate, "probe.yaml", diags);
        if (!doc || diags.hasErrors() || doc->templates.size() != 1)
            fuzz::fail("the fixed template does not load", diags.formatAll());
        return doc->templates.front();
    }();
    return t;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t from = 0;
    for (std::size_t nl; (nl = text.find('\n', from)) != std::string::npos; from = nl + 1)
        out.push_back(text.substr(from, nl - from));
    out.push_back(text.substr(from));
    return out;
}

tp::Value leaf() {
    tp::Value v = tp::Value::map();
    v.set("type", tp::Value::scalar("condition"));
    v.set("S", tp::Value::scalar("default"));
    return v;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    fuzz::useSmallLimits();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> in = lines(fuzz::text(data, size));
    in.resize(std::max<std::size_t>(in.size(), 3));
    const std::string& name = in[0];
    const tp::SourceLoc loc{tp::internPath("fuzz.yaml"), 1, 1};
    tp::Value items = tp::Value::list();
    for (std::size_t i = 3; i < in.size(); ++i) items.push(tp::Value::scalar(in[i], loc));

    tp::Diagnostics diags;
    tp::Substitution sub(name);
    sub.set("child", tp::Value::scalar(in[1], loc));
    sub.set("x", tp::Value::scalar(in[2], loc));
    sub.set("items", items);
    (void)sub.text(in[2], loc, diags);
    (void)sub.value(tp::Value::scalar(in[2], loc), diags);

    tp::Value body = tp::Value::map(loc);
    body.set("type", tp::Value::scalar("t/probe"));
    body.set("child", tp::Value::scalar(in[1], loc));
    body.set("x", tp::Value::scalar(in[2], loc));
    body.set("items", items);
    tp::InstanceExpansion once;
    (void)tp::expandInstanceOnce(name, loc, body, probe(), diags, once);

    // The instance in a document of its own, with its child and items declared as leaves.
    tp::Document doc;
    doc.path = "fuzz.yaml";
    doc.hasNodes = true;
    doc.templates.push_back(probe());
    doc.nodes.push_back({name, loc, body});
    std::set<std::string> declared{name};
    for (std::size_t i = 1; i < in.size(); ++i)
        if (i != 2 && declared.insert(in[i]).second) doc.nodes.push_back({in[i], loc, leaf()});
    const auto build = tp::buildFromDocument(std::move(doc));
    fuzz::runTicks(build->program, 5);
    return 0;
}
