#include "declaration_text.h"

#include "text_lines.h"
#include "yaml_reader.h"

#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace tp {

namespace {

// Lines [first, last] of the declaration of `d`, or nullopt when its place is not its name on a line of its
// own at column `col`.
std::optional<std::pair<std::size_t, std::size_t>> declarationLines(const TextLines& t, const NodeDecl& d,
                                                                    int& col) {
    const std::optional<std::size_t> o = t.offset(d.loc);
    if (!o || !t.scalarSpan(*o, d.name)) return std::nullopt;
    const std::size_t line = t.lineOf(*o);
    col = static_cast<int>(t.columnOf(*o));
    if (t.indent(line) != col) return std::nullopt;
    std::size_t from = line;
    if (const std::optional<std::size_t> b = t.offset(d.body.loc))
        if (const std::optional<std::size_t> e = t.flowEnd(*b))
            from = t.lineOf(*e - 1); // a flow body over lines
    return std::make_pair(t.attachedStart(line, col), t.regionEnd(from, col, true));
}

} // namespace

std::optional<std::string> declarationsText(const std::string& text, const std::vector<NodeDecl>& nodes,
                                            const std::vector<std::string>& names) {
    const TextLines t(text);
    std::unordered_map<std::string_view, const NodeDecl*> byName; // a subtree of 20,000 nodes: no scans
    for (const NodeDecl& n : nodes) byName.emplace(n.name, &n);
    std::string out;
    for (const std::string& name : names) {
        const auto found = byName.find(name);
        if (found == byName.end()) return std::nullopt;
        const NodeDecl* d = found->second;
        int col = 0;
        const std::optional<std::pair<std::size_t, std::size_t>> lines = declarationLines(t, *d, col);
        if (!lines) return std::nullopt;
        for (std::size_t l = lines->first; l <= lines->second; ++l) {
            std::size_t b = t.lineBegin(l);
            const std::size_t e = t.lineEnd(l);
            b += std::min<std::size_t>(static_cast<std::size_t>(std::min(col, t.indent(l))), e - b);
            out.append(text, b, e - b);
            out += '\n';
        }
    }
    // What is copied must be what the document says.
    Diagnostics diags;
    const std::optional<Value> read = readYaml(out, "<clipboard>", diags);
    if (!read || diags.hasErrors() || !read->isMap() || read->entries().size() != names.size())
        return std::nullopt;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const Value::Entry& e = read->entries()[i];
        if (e.key != names[i] || !(e.value == byName.at(names[i])->body)) return std::nullopt;
    }
    return out;
}

} // namespace tp
