// Every structured edit as a patch of the text (issue 10), over a corpus of hand-written files
// (tests/data/patch), our examples and ABTM-1's and ABTM-2's own files: each edit of document_edit.h is
// applied to every node of each file (a paste of the file's own lines to the first, a middle and the last)
// and to the file's own templates, once on the file as read and once one after the other, each on the
// text the edit before made. The patch must read as the edited document; keep every comment that did not
// belong to what was removed, in order (what moved takes its comments along); keep the line ends and the
// indentation width; change only the lines that hold a renamed name; and add only the lines of an added
// child. A patch that cannot be made (patchDocument gives nullopt, the editor then writes the canonical
// style) is counted per group of files; there must be none for the corpus written for this test.
#include "document_edit.h"
#include "document_io.h"
#include "line_diff.h"
#include "text_patch.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
#include <QtTest>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

using namespace tp;

namespace {

std::string readFile(const QString& path) {
    std::ifstream in(path.toStdString(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Lines split at "\n" only: a "\r" stays part of its line, so that line ends are compared too.
std::vector<std::string> splitLines(const std::string& s) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while (at < s.size()) {
        const std::size_t e = s.find('\n', at);
        if (e == std::string::npos) {
            out.push_back(s.substr(at));
            break;
        }
        out.push_back(s.substr(at, e - at));
        at = e + 1;
    }
    return out;
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
    return s;
}

int indentOf(const std::string& l) {
    std::size_t i = 0;
    while (i < l.size() && l[i] == ' ') ++i;
    return static_cast<int>(i);
}

bool isBlankLine(const std::string& l) {
    return trimmed(l).find_first_not_of(" \t") == std::string::npos;
}
bool isCommentLine(const std::string& l) {
    const std::size_t o = l.find_first_not_of(" \t");
    return o != std::string::npos && l[o] == '#';
}
bool startsWithDash(const std::string& l) {
    const std::size_t o = l.find_first_not_of(" \t");
    return o != std::string::npos && l[o] == '-' &&
           (o + 1 == l.size() || l[o + 1] == ' ' || l[o + 1] == '\r');
}

// ---- Comments, by a simple scan ----------------------------------------------------------------------

struct Comment {
    std::size_t line;
    std::string text; // from `#` to the end of the line, trailing spaces dropped
};

// Whether a block scalar's header ends the line (`key: |`, `- >-`, with a comment after it or not).
bool opensBlockScalar(const std::string& l) {
    std::string s = trimmed(l);
    if (const std::size_t h = s.find(" #"); h != std::string::npos) s = trimmed(s.substr(0, h));
    while (!s.empty() &&
           (s.back() == '-' || s.back() == '+' || std::isdigit(static_cast<unsigned char>(s.back()))))
        s.pop_back();
    if (s.empty() || (s.back() != '|' && s.back() != '>')) return false;
    s.pop_back();
    s = trimmed(s);
    return s.empty() || s.back() == ':' || s.back() == '-';
}

// The `#` comments of a text: outside quoted scalars (a quote starts one where a scalar may start) and
// outside block scalars' lines.
std::vector<Comment> commentsOf(const std::string& text) {
    std::vector<Comment> out;
    const std::vector<std::string> ls = splitLines(text);
    char quote = 0;
    int blockIndent = -1; // inside a block scalar: the indentation of the line that opened it
    for (std::size_t n = 0; n < ls.size(); ++n) {
        const std::string& l = ls[n];
        if (blockIndent >= 0) {
            if (isBlankLine(l) || indentOf(l) > blockIndent) continue;
            blockIndent = -1;
        }
        char before = ' ';
        for (std::size_t i = 0; i < l.size(); ++i) {
            const char c = l[i];
            if (quote) {
                if (c == quote && quote == '\'' && i + 1 < l.size() && l[i + 1] == '\'') {
                    ++i;
                } else if (c == '\\' && quote == '"') {
                    ++i;
                } else if (c == quote) {
                    quote = 0;
                }
            } else if ((c == '"' || c == '\'') && std::string(" \t[{,:-").find(before) != std::string::npos) {
                quote = c;
            } else if (c == '#' && (before == ' ' || before == '\t')) {
                out.push_back({n, trimmed(l.substr(i))});
                break;
            }
            before = c;
        }
        if (!quote && opensBlockScalar(l)) blockIndent = indentOf(l);
    }
    return out;
}

// ---- What a removal may take along -------------------------------------------------------------------

// The lines of the block entry or item whose key (or dash) is at `line`, column `col`: the comment lines
// directly above it at its column or deeper (not those that end the body above), and the lines below up to
// the next one at its column or less (a dash at the key's column continues a map entry), without the
// shallower comments at its end.
void markRegion(const std::vector<std::string>& ls, std::size_t line, int col, bool mapEntry,
                std::set<std::size_t>& out) {
    std::size_t first = line;
    while (first > 0 && isCommentLine(ls[first - 1]) && indentOf(ls[first - 1]) >= col) --first;
    // Deeper comments right after the body of what is above are that one's.
    std::size_t above = first;
    while (above > 0 && isBlankLine(ls[above - 1])) --above;
    if (above > 0 && !isCommentLine(ls[above - 1]) && indentOf(ls[above - 1]) > col)
        while (first < line && indentOf(ls[first]) > col) ++first;
    std::size_t last = line;
    for (std::size_t l = line + 1; l < ls.size(); ++l) {
        if (isBlankLine(ls[l])) continue;
        if (isCommentLine(ls[l])) {
            if (indentOf(ls[l]) > col) last = l;
            continue;
        }
        const int in = indentOf(ls[l]);
        if (in < col || (in == col && !(mapEntry && startsWithDash(ls[l])))) break;
        last = l;
    }
    for (std::size_t l = first; l <= last; ++l) out.insert(l);
}

// Whether what is at `l` is the first thing on its line (a flow entry after another is not).
bool startsItsLine(const std::vector<std::string>& ls, const SourceLoc& l) {
    if (!l.known() || static_cast<std::size_t>(l.line) > ls.size()) return false;
    return indentOf(ls[static_cast<std::size_t>(l.line - 1)]) == l.column - 1;
}

// Which of `na` things are in a longest common subsequence with `nb` others (`same(i, j)`).
std::vector<bool> inCommon(std::size_t na, std::size_t nb,
                           const std::function<bool(std::size_t, std::size_t)>& same) {
    std::vector<std::vector<int>> len(na + 1, std::vector<int>(nb + 1, 0));
    for (std::size_t i = na; i-- > 0;)
        for (std::size_t j = nb; j-- > 0;)
            len[i][j] = same(i, j) ? len[i + 1][j + 1] + 1 : std::max(len[i + 1][j], len[i][j + 1]);
    std::vector<bool> out(na, false);
    for (std::size_t i = 0, j = 0; i < na && j < nb;) {
        if (same(i, j)) {
            out[i] = true;
            ++i;
            ++j;
        } else if (len[i + 1][j] >= len[i][j + 1]) {
            ++i;
        } else {
            ++j;
        }
    }
    return out;
}

// The lines of what both `a` and `b` have, in another order: their comments move with them.
void movedLines(const std::vector<std::string>& ls, const Value& a, const Value& b,
                std::set<std::size_t>& out) {
    if (a.isMap() && b.isMap()) {
        const auto& ae = a.entries();
        const auto& be = b.entries();
        const std::vector<bool> kept = inCommon(
            ae.size(), be.size(), [&](std::size_t i, std::size_t j) { return ae[i].key == be[j].key; });
        for (std::size_t i = 0; i < ae.size(); ++i) {
            const Value::Entry* f = b.findEntry(ae[i].key);
            if (!f) continue;
            if (!kept[i] && startsItsLine(ls, ae[i].keyLoc))
                markRegion(ls, static_cast<std::size_t>(ae[i].keyLoc.line - 1), ae[i].keyLoc.column - 1, true,
                           out);
            movedLines(ls, ae[i].value, f->value, out);
        }
    } else if (a.isList() && b.isList()) {
        const auto& ai = a.items();
        const auto& bi = b.items();
        const std::vector<bool> kept =
            inCommon(ai.size(), bi.size(), [&](std::size_t i, std::size_t j) { return ai[i] == bi[j]; });
        for (std::size_t i = 0; i < ai.size(); ++i) {
            if (kept[i] || !ai[i].loc.known()) continue;
            const std::size_t line = static_cast<std::size_t>(ai[i].loc.line - 1);
            if (line < ls.size() && startsWithDash(ls[line]))
                markRegion(ls, line, indentOf(ls[line]), false, out);
        }
    }
}

// The lines of what `a` has and `b` has not (map entries by key, list items by value): their comments may
// go with them.
void removedLines(const std::vector<std::string>& ls, const Value& a, const Value& b,
                  std::set<std::size_t>& out) {
    if (a.isMap() && b.isMap()) {
        for (const auto& e : a.entries()) {
            const Value::Entry* f = b.findEntry(e.key);
            if (!f) {
                if (startsItsLine(ls, e.keyLoc))
                    markRegion(ls, static_cast<std::size_t>(e.keyLoc.line - 1), e.keyLoc.column - 1, true,
                               out);
            } else {
                removedLines(ls, e.value, f->value, out);
            }
        }
    } else if (a.isList() && b.isList()) {
        std::vector<bool> used(b.items().size(), false);
        for (const Value& i : a.items()) {
            bool found = false;
            for (std::size_t k = 0; k < b.items().size() && !found; ++k)
                if (!used[k] && b.items()[k] == i) used[k] = found = true;
            if (found || !i.loc.known()) continue;
            const std::size_t line = static_cast<std::size_t>(i.loc.line - 1);
            if (line < ls.size() && startsWithDash(ls[line]))
                markRegion(ls, line, indentOf(ls[line]), false, out);
        }
    }
}

// ---- Renames -----------------------------------------------------------------------------------------

// Whether `b` is `a` with some occurrences of `from` written `to`.
bool isRenamed(const std::string& a, const std::string& b, const std::string& from, const std::string& to) {
    std::vector<std::vector<signed char>> memo(a.size() + 1, std::vector<signed char>(b.size() + 1, -1));
    std::function<bool(std::size_t, std::size_t)> match = [&](std::size_t i, std::size_t j) -> bool {
        if (i == a.size() || j == b.size()) return i == a.size() && j == b.size();
        signed char& m = memo[i][j];
        if (m >= 0) return m;
        bool ok = a[i] == b[j] && match(i + 1, j + 1);
        if (!ok && a.compare(i, from.size(), from) == 0 && b.compare(j, to.size(), to) == 0)
            ok = match(i + from.size(), j + to.size());
        m = ok;
        return ok;
    };
    return match(0, 0);
}

bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

// Whether `text` reads `__STATE__name` (as a whole identifier).
// Where `text` reads `__STATE__name` (as a whole identifier): the offsets.
std::vector<std::size_t> statesOf(const std::string& text, const std::string& name) {
    const std::string s = "__STATE__" + name;
    std::vector<std::size_t> out;
    for (std::size_t at = text.find(s); at != std::string::npos; at = text.find(s, at + 1)) {
        const std::size_t e = at + s.size();
        if ((at == 0 || !isIdentChar(text[at - 1])) && (e == text.size() || !isIdentChar(text[e])))
            out.push_back(at);
    }
    return out;
}

// The lines (0-based) of the scalars in `v` that name `name` or read its state: they must change.
void referenceLines(const Value& v, const std::string& name, std::set<std::size_t>& out) {
    if (v.isScalar() && v.loc.known()) {
        if (v.text() == name) out.insert(static_cast<std::size_t>(v.loc.line - 1));
        for (std::size_t at : statesOf(v.text(), name)) // a scalar over lines: the line of each
            out.insert(static_cast<std::size_t>(v.locate(static_cast<int>(at)).line - 1));
    }
    for (const Value& i : v.items()) referenceLines(i, name, out);
    for (const auto& e : v.entries()) {
        if (e.keyLoc.known() && !statesOf(e.key, name).empty())
            out.insert(static_cast<std::size_t>(e.keyLoc.line - 1));
        referenceLines(e.value, name, out);
    }
}

// ---- The edits ---------------------------------------------------------------------------------------

struct Edit {
    std::string label;
    std::function<bool(Document&)> apply;
    enum class Check { None, Rename, AddChild, Removes } check = Check::None;
    std::string from, to;             // Rename: what a line may have instead of what
    std::set<std::size_t> mustChange; // Rename: the lines (0-based) of the name
    std::string parent, child;        // AddChild
    std::string pasted;               // a paste: the text pasted (patchDocument writes its lines)
};

bool isControlType(const std::string& t) {
    static const std::set<std::string> kinds = {"sequence", "selector", "skipper",
                                                "parallel", "fallback", "rssequence"};
    return kinds.count(t) > 0;
}

bool hasChildrenList(const NodeDecl& n) {
    const Value* c = n.body.find("children");
    return isControlType(n.type()) || (n.isTemplated() && c && c->isList());
}

// The first, a middle and the last of `n` things (each once).
std::vector<std::size_t> sample(std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t i : {std::size_t(0), n / 2, n - 1})
        if (n > 0 && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    return out;
}

// An edit of template `t`'s node collection.
std::function<bool(Document&)> inTemplate(const std::string& t, std::function<bool(NodeList&)> op) {
    return [t, op](Document& d) {
        for (TemplateDecl& decl : d.templates)
            if (decl.name == t && !decl.builtin) {
                NodeList l = templateNodes(decl);
                if (!op(l)) return false;
                setTemplateNodes(decl, std::move(l));
                return true;
            }
        return false;
    };
}

void nodeEdits(const Document& doc, const NodeDecl& n, std::vector<Edit>& out) {
    const std::string name = n.name;
    auto add = [&](std::string label, std::function<bool(Document&)> f,
                   Edit::Check c = Edit::Check::Removes) {
        Edit e;
        e.label = std::move(label) + "(" + name + ")";
        e.apply = std::move(f);
        e.check = c;
        out.push_back(std::move(e));
    };
    {
        Edit e;
        e.to = uniqueName(doc, name + "_r");
        e.label = "renameNode(" + name + " -> " + e.to + ")";
        e.from = name;
        e.check = Edit::Check::Rename;
        e.apply = [name, to = e.to](Document& d) { return renameNode(d, name, to); };
        if (n.loc.known()) e.mustChange.insert(static_cast<std::size_t>(n.loc.line - 1));
        for (const NodeDecl& m : doc.nodes) referenceLines(m.body, name, e.mustChange);
        if (const Value* rc = doc.common.isMap() ? doc.common.find("root_child") : nullptr)
            referenceLines(*rc, name, e.mustChange);
        referenceLines(doc.root, name, e.mustChange);
        out.push_back(std::move(e));
    }
    add("deleteSubtree", [name](Document& d) { return deleteSubtree(d, name); });
    add("deleteKeepChildren", [name](Document& d) { return deleteKeepChildren(d, name); });
    if (hasChildrenList(n)) {
        for (int index : {-1, 0}) {
            Edit e;
            e.child = uniqueName(doc, "probe");
            e.parent = name;
            e.label = "addNode(" + e.child + " under " + name + " at " + std::to_string(index) + ")";
            e.check = Edit::Check::AddChild;
            e.apply = [name, child = e.child, index](Document& d) {
                return addNode(d.nodes, newNode(child, "condition"), name, index);
            };
            out.push_back(std::move(e));
        }
        const std::string other = n.type() == "selector" ? "sequence" : "selector";
        if (!n.isTemplated())
            add("changeType", [name, other](Document& d) { return changeType(d.nodes, name, other); });
        const std::vector<std::string> kids = childrenOf(doc.nodes, name);
        MakeTemplateSpec whole{uniqueName(doc, "made"), name, {}, {}};
        add("makeTemplate", [whole](Document& d) { return makeTemplate(d, whole); });
        if (!kids.empty()) {
            MakeTemplateSpec withArg{uniqueName(doc, "made"), name, {{kids.back(), "child"}}, {}};
            add("makeTemplate+arg", [withArg](Document& d) { return makeTemplate(d, withArg); });
        }
    }
    {
        NodeDecl sel = newNode(uniqueName(doc, "wrap"), "selector");
        sel.body.remove("children");
        add("insertParent", [name, sel](Document& d) { return insertParent(d, name, sel); });
    }
    for (const NodeDecl& target : doc.nodes) {
        const std::vector<std::string> below = subtree(doc.nodes, name);
        if (!hasChildrenList(target) || target.name == parentOf(doc.nodes, name) ||
            std::find(below.begin(), below.end(), target.name) != below.end())
            continue;
        const std::string to = target.name;
        add("moveNode to " + to, [name, to](Document& d) { return moveNode(d, name, to, -1); });
        break;
    }
    add("moveNode to top", [name](Document& d) { return moveNode(d, name, "", -1); });
    add("moveAmongSiblings +1", [name](Document& d) { return moveAmongSiblings(d.nodes, name, 1); });
    add("moveAmongSiblings -1", [name](Document& d) { return moveAmongSiblings(d.nodes, name, -1); });
    add("setField color",
        [name](Document& d) { return setField(d.nodes, name, "color", Value::scalar("red")); });
    if (n.type() == "condition") {
        for (const char* key : {"S", "F", "R", "expr"})
            if (n.body.find(key)) {
                const std::string k = key;
                add("setField " + k, [name, k](Document& d) {
                    return setField(d.nodes, name, k, Value::scalar(k == "expr" ? "y > 2" : "y = 2"));
                });
                break;
            }
        add("setField F new", [name](Document& d) {
            const NodeDecl* n = d.findNode(name);
            return n && !n->body.find("F") && setField(d.nodes, name, "F", Value::scalar("y < 0"));
        });
        add("switchConditionStyle", [name](Document& d) { return switchConditionStyle(d.nodes, name); });
    }
    if (n.type() == "action") {
        Value assign = Value::map();
        assign.set("z", Value::scalar("1"));
        add("setField assign",
            [name, assign](Document& d) { return setField(d.nodes, name, "assign", assign); });
    }
    for (const auto& e : n.body.entries())
        if (e.key != "type" && e.key != "children" && e.key != "parent") {
            const std::string k = e.key;
            add("removeField " + k, [name, k](Document& d) { return removeField(d.nodes, name, k); });
            break;
        }
    if (n.isTemplated()) add("inlineInstance", [name](Document& d) { return inlineInstance(d, name); });
    const std::string yaml = subtreeToYaml(doc.nodes, name);
    const std::string parent = parentOf(doc.nodes, name);
    add("pasteSubtree", [yaml, parent](Document& d) { return pasteSubtree(d.nodes, d, yaml, parent, -1); });
}

void templateEdits(const Document& doc, const TemplateDecl& t, std::vector<Edit>& out) {
    const std::string name = t.name;
    {
        Edit e;
        e.from = name;
        e.to = name + "_r";
        e.label = "renameTemplate(" + name + " -> " + e.to + ")";
        e.check = Edit::Check::Rename;
        e.apply = [name, to = e.to](Document& d) { return renameTemplate(d, name, to); };
        if (t.loc.known()) e.mustChange.insert(static_cast<std::size_t>(t.loc.line - 1));
        for (const NodeDecl& n : doc.nodes)
            if (n.templateName() == name)
                if (const Value::Entry* te = n.body.findEntry("type"); te && te->value.loc.known())
                    e.mustChange.insert(static_cast<std::size_t>(te->value.loc.line - 1));
        out.push_back(std::move(e));
    }
    const NodeList nodes = templateNodes(t);
    std::vector<std::string> members;
    for (const NodeDecl& n : nodes)
        if (n.name != "$name") members.push_back(n.name);
    for (std::size_t i : sample(members.size())) {
        const std::string m = members[i];
        const bool tilde = m.starts_with("~");
        Edit e;
        e.from = tilde ? m.substr(1) : m;
        e.to = e.from + "_r";
        e.label = "renameInTemplate(" + name + ": " + m + " -> " + (tilde ? "~" : "") + e.to + ")";
        e.check = Edit::Check::Rename;
        e.apply = [name, m, to = (tilde ? "~" : "") + e.to](Document& d) {
            return renameInTemplate(d, name, m, to);
        };
        out.push_back(std::move(e));
        auto add = [&](std::string label, std::function<bool(NodeList&)> op) {
            Edit x;
            x.label = label + "(" + name + ": " + m + ")";
            x.apply = inTemplate(name, std::move(op));
            x.check = Edit::Check::Removes;
            out.push_back(std::move(x));
        };
        add("deleteSubtree", [m](NodeList& l) { return deleteSubtree(l, m); });
        add("setField color", [m](NodeList& l) { return setField(l, m, "color", Value::scalar("red")); });
        add("moveAmongSiblings +1", [m](NodeList& l) { return moveAmongSiblings(l, m, 1); });
        add("insertParent", [m](NodeList& l) {
            NodeDecl sel = newNode("~wrap", "selector");
            sel.body.remove("children");
            return insertParent(l, m, sel);
        });
    }
    for (const NodeDecl& n : nodes)
        if (n.name == "$name" && hasChildrenList(n)) {
            Edit x;
            x.label = "addNode(~probe under $name of " + name + ")";
            x.apply = inTemplate(
                name, [](NodeList& l) { return addNode(l, newNode("~probe", "condition"), "$name"); });
            x.check = Edit::Check::Removes;
            out.push_back(std::move(x));
        }
}

// The declarations of `name`'s subtree as `text` writes them, comments included, at column 0: what a cut
// or copy puts on the clipboard. "" when one is not a block entry on its own line.
std::string declarationLines(const std::string& text, const Document& doc, const std::string& name) {
    const std::vector<std::string> ls = splitLines(text);
    std::string out;
    for (const std::string& n : subtree(doc.nodes, name)) {
        const NodeDecl* d = doc.findNode(n);
        if (!d || !startsItsLine(ls, d->loc)) return {};
        std::set<std::size_t> lines;
        markRegion(ls, static_cast<std::size_t>(d->loc.line - 1), d->loc.column - 1, true, lines);
        for (std::size_t l : lines) {
            const std::string line = trimmed(ls[l]);
            out += line.substr(static_cast<std::size_t>(std::min(indentOf(line), d->loc.column - 1))) + "\n";
        }
    }
    return out;
}

std::vector<Edit> editsOf(const Document& doc, const std::string& text) {
    std::vector<Edit> out;
    for (std::size_t i = 0; i < doc.nodes.size(); ++i) nodeEdits(doc, doc.nodes[i], out);
    // Pasting what a cut or copy of the file's own lines gives: the copy keeps them, renamed.
    for (std::size_t i : sample(doc.nodes.size())) {
        Edit e;
        e.pasted = declarationLines(text, doc, doc.nodes[i].name);
        if (e.pasted.empty()) continue;
        e.label = "paste own lines(" + doc.nodes[i].name + ")";
        e.check = Edit::Check::Removes;
        e.apply = [yaml = e.pasted, parent = parentOf(doc.nodes, doc.nodes[i].name)](Document& d) {
            return pasteSubtree(d.nodes, d, yaml, parent, -1);
        };
        out.push_back(std::move(e));
    }
    for (const TemplateDecl& t : doc.templates)
        if (!t.builtin) templateEdits(doc, t, out);
    Edit top;
    top.label = "addNode(top-level)";
    top.check = Edit::Check::Removes;
    top.apply = [name = uniqueName(doc, "spare")](Document& d) {
        d.hasNodes = true; // as the reader sees a template library that got a node
        return addNode(d.nodes, newNode(name, "action"), "");
    };
    out.push_back(std::move(top));
    return out;
}

// ---- The checks --------------------------------------------------------------------------------------

std::optional<Document> parse(const std::string& text, const std::string& path) {
    Diagnostics d;
    return parseDocument(text, path, d);
}

std::string numbered(const std::vector<std::string>& ls, std::size_t from, std::size_t to, char mark) {
    std::string s;
    for (std::size_t i = from; i < to && i < ls.size(); ++i)
        s += std::string(1, mark) + std::to_string(i + 1) + ": " + ls[i] + "\n";
    return s;
}

// A short diff of two texts, for the messages.
std::string diffOf(const std::string& a, const std::string& b) {
    const auto x = splitLines(a), y = splitLines(b);
    const auto hunks = diffLines(
        static_cast<int>(x.size()), static_cast<int>(y.size()),
        [&](int i, int j) { return x[static_cast<std::size_t>(i)] == y[static_cast<std::size_t>(j)]; }, 400);
    if (!hunks) return "(too different)\n";
    std::string s;
    for (const LineHunk& h : *hunks) {
        s += numbered(x, static_cast<std::size_t>(h.aBegin), static_cast<std::size_t>(h.aEnd), '-');
        s += numbered(y, static_cast<std::size_t>(h.bBegin), static_cast<std::size_t>(h.bEnd), '+');
    }
    return s;
}

// What is wrong with the comments of `patched` ("" when nothing).
std::string checkComments(const std::string& text, const std::string& patched,
                          const std::set<std::size_t>& mayGo, const std::set<std::size_t>& mayMove,
                          const std::string& pasted) {
    const std::vector<Comment> before = commentsOf(text), after = commentsOf(patched);
    // Every comment that must stay is there, in order; those of what moved are there somewhere.
    std::size_t k = 0;
    std::multiset<std::string> moved, all;
    for (const Comment& c : before) {
        all.insert(c.text);
        if (mayMove.count(c.line) && !mayGo.count(c.line)) moved.insert(c.text);
        if (mayMove.count(c.line) || mayGo.count(c.line)) continue;
        std::size_t f = k;
        while (f < after.size() && after[f].text != c.text) ++f;
        if (f == after.size())
            return "lost or reordered the comment of line " + std::to_string(c.line + 1) + ": " + c.text;
        k = f + 1;
    }
    // Nothing else appears (but what was pasted).
    for (const Comment& c : commentsOf(pasted)) all.insert(c.text);
    for (const Comment& c : after) {
        if (const auto m = moved.find(c.text); m != moved.end()) moved.erase(m);
        const auto a = all.find(c.text);
        if (a == all.end()) return "a comment that was not there, or twice: " + c.text;
        all.erase(a);
    }
    if (!moved.empty()) return "lost the comment of what moved: " + *moved.begin();
    return {};
}

std::string checkRename(const std::string& text, const std::string& patched, const Edit& e) {
    const auto x = splitLines(text), y = splitLines(patched);
    if (x.size() != y.size())
        return "the rename changed the number of lines (" + std::to_string(x.size()) + " -> " +
               std::to_string(y.size()) + ")";
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] != y[i] && !isRenamed(x[i], y[i], e.from, e.to))
            return "line " + std::to_string(i + 1) + " changed beyond the name:\n-" + x[i] + "\n+" + y[i];
        if (x[i] == y[i] && e.mustChange.count(i))
            return "line " + std::to_string(i + 1) + " holds the name but did not change: " + x[i];
    }
    return {};
}

// Whether `b` is `a` with one run of text inserted that holds `what`.
bool isInsertion(const std::string& a, const std::string& b, const std::string& what) {
    if (b.size() <= a.size()) return false;
    const std::size_t n = b.size() - a.size();
    for (std::size_t at = 0; at <= a.size(); ++at)
        if (b.compare(0, at, a, 0, at) == 0 && b.compare(at + n, std::string::npos, a, at) == 0 &&
            b.substr(at, n).find(what) != std::string::npos)
            return true;
    return false;
}

// An added child: its parent's children line gets the name (flow) or one item line is added (block), and
// the new declaration's lines are added; nothing else changes.
std::string checkAddChild(const std::string& text, const std::string& patched, const Edit& e) {
    const auto x = splitLines(text);
    auto y = splitLines(patched);
    // The new block declaration out first: `child:` and the deeper lines below it.
    bool declared = false;
    for (std::size_t j = 0; j < y.size() && !declared; ++j) {
        const std::size_t o = y[j].find_first_not_of(' ');
        if (o == std::string::npos || y[j].compare(o, e.child.size() + 1, e.child + ":") != 0) continue;
        std::size_t end = j + 1;
        while (end < y.size() && !isBlankLine(y[end]) && indentOf(y[end]) > static_cast<int>(o)) ++end;
        y.erase(y.begin() + static_cast<std::ptrdiff_t>(j), y.begin() + static_cast<std::ptrdiff_t>(end));
        declared = true;
    }
    const auto hunks = diffLines(
        static_cast<int>(x.size()), static_cast<int>(y.size()),
        [&](int i, int j) { return x[static_cast<std::size_t>(i)] == y[static_cast<std::size_t>(j)]; }, 400);
    if (!hunks) return "too many lines changed";
    int items = 0, changed = 0;
    for (const LineHunk& h : *hunks) {
        const int removed = h.aEnd - h.aBegin;
        if (removed > h.bEnd - h.bBegin) return "lines removed:\n" + diffOf(text, patched);
        // The same lines with the new name (or its flow declaration) written into them, then added ones.
        for (int k = 0; k < removed; ++k) {
            const std::string& a = x[static_cast<std::size_t>(h.aBegin + k)];
            const std::string& b = y[static_cast<std::size_t>(h.bBegin + k)];
            if (isInsertion(a, b, ",") && b.size() == a.size() + 1)
                continue; // the flow element before the new one's line gets its comma
            ++changed;
            if (!isInsertion(a, b, e.child))
                return "a line changed beyond the new name:\n" + diffOf(text, patched);
        }
        for (int j = h.bBegin + removed; j < h.bEnd; ++j) {
            const std::string& l = y[static_cast<std::size_t>(j)];
            if (isBlankLine(l)) continue; // the blank line that keeps the spacing of the declarations
            if (!startsWithDash(l) || l.find(e.child) == std::string::npos)
                return "an added line that is neither the new item nor its declaration: " + l + "\n" +
                       diffOf(text, patched);
            ++items;
        }
    }
    if (items + changed + (declared ? 1 : 0) != 2 || items > 1)
        return "expected one changed children line or one item line, and one declaration:\n" +
               diffOf(text, patched);
    return {};
}

// What is wrong with the line ends and the indentation of `patched`: CRLF stays CRLF and LF stays LF; new
// lines are indented by the file's own width (the greatest common divisor of its indentations).
std::string checkLayout(const std::string& text, const std::string& patched, bool indentation) {
    auto crlf = [](const std::string& s) {
        std::size_t n = 0, cr = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s[i] == '\n') {
                ++n;
                cr += i > 0 && s[i - 1] == '\r';
            }
        return std::make_pair(n, cr);
    };
    const auto [n, cr] = crlf(text);
    const auto [pn, pcr] = crlf(patched);
    if ((cr == n && pcr != pn) || (cr == 0 && pcr != 0)) return "line ends changed";
    const auto x = splitLines(text), y = splitLines(patched);
    int width = 0;
    for (const std::string& l : x)
        if (!isBlankLine(l) && !isCommentLine(l)) width = std::gcd(width, indentOf(l));
    if (width < 2 || !indentation) return {};
    const auto hunks = diffLines(
        static_cast<int>(x.size()), static_cast<int>(y.size()),
        [&](int i, int j) { return x[static_cast<std::size_t>(i)] == y[static_cast<std::size_t>(j)]; }, 1000);
    for (const LineHunk& h : hunks ? *hunks : std::vector<LineHunk>{})
        for (int j = h.bBegin; j < h.bEnd; ++j) {
            const std::string& l = y[static_cast<std::size_t>(j)];
            if (!isBlankLine(l) && indentOf(l) % width != 0)
                return "a new line not indented by " + std::to_string(width) + ": " + l;
        }
    return {};
}

struct Counts {
    int edits = 0, patched = 0, fallback = 0;
};

std::map<std::string, Counts>& counts() {
    static std::map<std::string, Counts> c;
    return c;
}

QString resources() {
    return QStringLiteral(TREEPLATE_RESOURCES);
}

} // namespace

class TestPatchCorpus : public QObject {
    Q_OBJECT
  private slots:
    void everyEditIsAPatch_data();
    void everyEditIsAPatch();
    void editsInARow_data() { everyEditIsAPatch_data(); }
    void editsInARow();
    void cleanupTestCase();
};

void TestPatchCorpus::everyEditIsAPatch_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("group");
    const std::vector<std::pair<QString, QString>> dirs = {
        {QStringLiteral(TREEPLATE_PATCH_DATA), QStringLiteral("patch")},
        {resources() + QStringLiteral("/examples"), QStringLiteral("examples")},
        {QStringLiteral(TREEPLATE_SHARED_EXAMPLES "/abtm"), QStringLiteral("abtm")},
        {QStringLiteral(TREEPLATE_SHARED_EXAMPLES "/abtm2"), QStringLiteral("abtm2")},
    };
    for (const auto& [dir, group] : dirs) {
        QVERIFY2(QFileInfo(dir).isDir(), qPrintable(dir));
        QStringList files;
        QDirIterator it(dir, {QStringLiteral("*.yaml"), QStringLiteral("*.yml")}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext()) files << it.next();
        files.sort();
        for (const QString& f : files)
            QTest::newRow(qPrintable(group + QLatin1Char('/') + QDir(dir).relativeFilePath(f))) << f << group;
    }
}

// What is wrong with `patched` as the text of `e` applied to `before` (read from `text`): "" if nothing.
std::string whatIsWrong(const std::string& text, const Document& before, const Document& after, const Edit& e,
                        const std::string& patched) {
    const std::optional<Document> read = parse(patched, before.path);
    if (!read || !(*read == after)) return "the patch does not read as the edited document";
    const std::vector<std::string> ls = splitLines(text);
    std::set<std::size_t> mayGo, mayMove;
    if (e.check != Edit::Check::Rename) {
        removedLines(ls, documentToValue(before), documentToValue(after), mayGo);
        movedLines(ls, documentToValue(before), documentToValue(after), mayMove);
    }
    std::string why = checkComments(text, patched, mayGo, mayMove, e.pasted);
    if (why.empty()) why = checkLayout(text, patched, e.pasted.empty()); // pasted lines are as pasted
    if (why.empty() && e.check == Edit::Check::Rename) why = checkRename(text, patched, e);
    if (why.empty() && e.check == Edit::Check::AddChild) why = checkAddChild(text, patched, e);
    return why;
}

// The file of the row, read; nullopt (and the row skipped) when it is not a tree document.
std::optional<std::pair<std::string, Document>> rowFile() {
    QFETCH(QString, file);
    const std::string text = readFile(file);
    const std::optional<Document> doc = parse(text, file.toStdString());
    if (!doc || doc->sectionPlaces.empty() || (doc->nodes.empty() && doc->templates.empty()))
        return std::nullopt;
    return std::make_pair(text, *doc);
}

void report(const QString& group, const std::vector<std::string>& failures,
            const std::vector<std::string>& fallbacks, int patched) {
    qInfo("%d edits: %d patched, %d fallback", int(fallbacks.size()) + patched, patched,
          int(fallbacks.size()));
    for (const std::string& f : fallbacks) qInfo("fallback (canonical style): %s", f.c_str());
    for (const std::string& f : failures) qWarning("%s", f.c_str());
    QVERIFY2(failures.empty(),
             qPrintable(QString::number(failures.size()) + QStringLiteral(" wrong patches")));
    if (group == QLatin1String("patch"))
        QVERIFY2(fallbacks.empty(),
                 qPrintable(QString::number(fallbacks.size()) + QStringLiteral(" fallbacks")));
}

void TestPatchCorpus::everyEditIsAPatch() {
    QFETCH(QString, group);
    const auto row = rowFile();
    if (!row) QSKIP("not a tree document");
    const auto& [text, before] = *row;
    QVERIFY(patchDocument(text, before, before) == text);
    Counts& c = counts()[group.toStdString()];
    std::vector<std::string> failures, fallbacks;
    int patched = 0;
    for (const Edit& e : editsOf(before, text)) {
        Document after = before;
        if (!e.apply(after) || after == before) continue;
        ++c.edits;
        const std::optional<std::string> p =
            patchDocument(text, before, after, e.pasted.empty() ? nullptr : &e.pasted);
        if (!p) {
            ++c.fallback;
            fallbacks.push_back(e.label);
            continue;
        }
        ++c.patched;
        ++patched;
        if (const std::string why = whatIsWrong(text, before, after, e, *p); !why.empty())
            failures.push_back(e.label + ": " + why + "\n" + diffOf(text, *p));
        if (qEnvironmentVariableIsSet("TREEPLATE_PATCH_DUMP"))
            qInfo("%s\n%s", e.label.c_str(), diffOf(text, *p).c_str());
    }
    report(group, failures, fallbacks, patched);
}

// The edits one after the other, each on the text the one before made: what a session does.
void TestPatchCorpus::editsInARow() {
    QFETCH(QString, group);
    const auto row = rowFile();
    if (!row) QSKIP("not a tree document");
    std::string text = row->first;
    Document before = row->second;
    std::vector<std::string> failures, fallbacks;
    int patched = 0;
    // What keeps the nodes first, what removes them last, so that most edits find theirs.
    std::vector<Edit> edits = editsOf(row->second, row->first);
    auto rank = [](const Edit& e) {
        for (const char* last : {"delete", "makeTemplate", "inlineInstance", "paste"})
            if (e.label.starts_with(last)) return 2;
        return e.check == Edit::Check::Rename ? 1 : 0;
    };
    std::stable_sort(edits.begin(), edits.end(),
                     [&](const Edit& x, const Edit& y) { return rank(x) < rank(y); });
    for (Edit e : edits) {
        e.mustChange.clear(); // its lines are those of the first text
        Document after = before;
        if (!e.apply(after) || after == before) continue;
        const std::optional<std::string> p =
            patchDocument(text, before, after, e.pasted.empty() ? nullptr : &e.pasted);
        if (!p) {
            fallbacks.push_back(e.label);
            continue;
        }
        ++patched;
        if (const std::string why = whatIsWrong(text, before, after, e, *p); !why.empty()) {
            failures.push_back(e.label + ": " + why + "\n" + diffOf(text, *p));
            break; // what follows would start from a wrong text
        }
        text = *p;
        before = *parse(text, before.path);
    }
    report(group, failures, fallbacks, patched);
}

void TestPatchCorpus::cleanupTestCase() {
    for (const auto& [group, c] : counts())
        qInfo("%s: %d edits, %d patched, %d fallback", group.c_str(), c.edits, c.patched, c.fallback);
}

QTEST_MAIN(TestPatchCorpus)
#include "test_patch_corpus.moc"
