#include "samples_reader.h"

#include "input_limits.h"
#include "value.h"
#include "yaml_reader.h" // readTextFile

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <istream>
#include <optional>
#include <streambuf>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tp {
namespace {

SourceLoc locOf(const YAML::Mark& m, const std::string* file) {
    if (m.line < 0) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
}

// The text as a read-only stream buffer: yaml-cpp reads it in place, without a copy.
class TextBuf : public std::streambuf {
  public:
    explicit TextBuf(const std::string& s) {
        char* b = const_cast<char*>(s.data()); // never written: the get area only
        setg(b, b, b + s.size());
    }
};

std::size_t valueCount(const Value& v) {
    std::size_t n = 1;
    for (const Value& i : v.items()) n += valueCount(i);
    for (const Value::Entry& e : v.entries()) n += valueCount(e.value);
    return n;
}

// Only its kind and place: what a value outside the samples is needed for.
Value shell(const Value& v) {
    switch (v.kind()) {
    case Value::Kind::Scalar:
        return Value::scalar({}, v.loc);
    case Value::Kind::List:
        return Value::list(v.loc);
    case Value::Kind::Map:
        return Value::map(v.loc);
    case Value::Kind::Null:
        break;
    }
    return Value::null(v.loc);
}

// The keys of one map, for the duplicate check: a scan while the map is small, then a hash table.
class KeyLines {
  public:
    // The line `key` was first written on, or nothing (and it is added, written on `line`).
    std::optional<int> seen(const std::string& key, int line) {
        if (table_.empty()) {
            for (const auto& [k, l] : small_)
                if (k == key) return l;
            if (small_.size() < 16) {
                small_.emplace_back(key, line);
                return std::nullopt;
            }
            for (auto& [k, l] : small_) table_.emplace(std::move(k), l);
            small_.clear();
        }
        auto [it, fresh] = table_.emplace(key, line);
        if (fresh) return std::nullopt;
        return it->second;
    }

  private:
    std::vector<std::pair<std::string, int>> small_;
    std::unordered_map<std::string, int> table_;
};

// Builds a value only inside a sample (handed to the compiler when it is complete, then dropped) and
// inside an anchored node (an alias may copy it into a sample). Elsewhere it keeps only what the checks
// need: keys, kinds and places. The rules for keys and aliases are those of readYaml's builder, its limit on
// what aliases copy in (inputLimits().maxAliasNodes) included.
class SampleReader : public YAML::EventHandler {
  public:
    SampleReader(const std::string* file, SampleCompiler& out) : file_(file), out_(out) {}

    Diagnostics& diags() { return diags_; }

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}

    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        deliver(Value::null(locOf(mark, file_)), anchor);
    }

    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const SourceLoc loc = locOf(mark, file_);
        if (anchor >= anchors_.size() || !anchors_[anchor].done) {
            error(loc, "an alias cannot refer to a node that contains it");
            deliver(Value::null(loc), 0);
            return;
        }
        const Anchor& a = anchors_[anchor];
        if (keyPosition()) {
            if (a.value.isScalar())
                key(a.value.text(), a.value.loc);
            else
                badKey(a.value.loc);
            return;
        }
        // Nested aliases (`&b [*a, *a, ...]`) grow the copies exponentially (billion laughs). Counted even
        // where no copy is made, so that the file is refused as readYaml refuses it.
        const std::size_t limit = inputLimits().maxAliasNodes;
        if (aliasBudgetHit_ || a.values > limit - aliasValues_) {
            if (!aliasBudgetHit_) diags_.error(loc, aliasLimitMessage());
            aliasBudgetHit_ = true;
            deliver(Value::null(loc), 0);
            return;
        }
        aliasValues_ += a.values;
        deliver(wantsValue() ? Value(a.value) : shell(a.value), 0);
    }

    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  const std::string& text) override {
        const SourceLoc loc = locOf(mark, file_);
        if (keyPosition() && anchor == 0) {
            key(text, loc);
            return;
        }
        Value v = Value::scalar(text, loc);
        v.quoted = tag == "!";
        deliver(std::move(v), anchor);
    }

    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(Value::list(locOf(mark, file_)), anchor);
    }
    void OnSequenceEnd() override { close(); }

    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open(Value::map(locOf(mark, file_)), anchor);
    }
    void OnMapEnd() override { close(); }

  private:
    struct Frame {
        Value value; // built when `keep`; otherwise only its kind and place
        YAML::anchor_t anchor = 0;
        bool keep = false;      // inside a sample or an anchored node
        bool samples = false;   // a list whose items are the samples
        bool top = false;       // the file's top-level node
        bool quiet = false;     // not kept (a key that is a list or map, a dropped value): no diagnostics
        bool haveKey = false;   // map: a key was read, its value comes next
        bool dropValue = false; // map: the pending key was a duplicate or not a text
        std::string key;        // the top map's pending key (is it `samples`?)
        KeyLines keys;
    };
    struct Anchor {
        Value value;
        std::size_t values = 0; // what a copy of it costs the alias budget
        bool done = false;
    };

    bool keyPosition() const {
        return !stack_.empty() && stack_.back().value.isMap() && !stack_.back().haveKey;
    }
    bool quiet() const {
        if (stack_.empty()) return false;
        const Frame& f = stack_.back();
        return f.quiet || (f.value.isMap() && (!f.haveKey || f.dropValue));
    }
    bool samplesKey(const Frame& f) const { return f.top && f.haveKey && !f.dropValue && f.key == "samples"; }
    // Whether the value that comes next is kept (or compiled) rather than only checked.
    bool wantsValue() const {
        if (stack_.empty()) return false;
        const Frame& f = stack_.back();
        return f.keep || f.samples || samplesKey(f);
    }
    void error(const SourceLoc& loc, std::string message) {
        if (!quiet()) diags_.error(loc, std::move(message));
    }

    void open(Value v, YAML::anchor_t anchor) {
        Frame f;
        f.quiet = quiet();
        f.anchor = anchor;
        if (anchor != 0) anchorSlot(anchor).done = false;
        if (stack_.empty()) {
            f.top = true;
            f.samples = v.isList();
        } else {
            const Frame& parent = stack_.back();
            f.keep = parent.keep || parent.samples;
            f.samples = v.isList() && samplesKey(parent);
        }
        f.keep = f.keep || anchor != 0;
        f.value = std::move(v);
        stack_.push_back(std::move(f));
    }

    void close() {
        Frame f = std::move(stack_.back());
        stack_.pop_back();
        if (keyPosition()) {
            remember(f.anchor, f.value);
            badKey(f.value.loc);
            return;
        }
        if (f.top && f.value.isMap() && !sawSamples_)
            diags_.error(f.value.loc, "an input file needs a top-level `samples:` list");
        deliver(std::move(f.value), f.anchor, f.samples);
    }

    Anchor& anchorSlot(YAML::anchor_t anchor) {
        if (anchor >= anchors_.size()) anchors_.resize(anchor + 1);
        return anchors_[anchor];
    }
    void remember(YAML::anchor_t anchor, const Value& v) {
        if (anchor == 0) return;
        Anchor& a = anchorSlot(anchor);
        a.value = v;
        a.values = valueCount(v);
        a.done = true;
    }

    // A key that is a text: checked for duplicates; in a kept map added with a null value that its value
    // replaces.
    void key(const std::string& text, const SourceLoc& loc) {
        Frame& f = stack_.back();
        f.haveKey = true;
        f.dropValue = false;
        if (std::optional<int> first = f.keys.seen(text, loc.line)) {
            error(loc, "duplicate key `" + text + "` (first written at line " + std::to_string(*first) +
                           "); the second is ignored");
            f.dropValue = true;
            return;
        }
        if (f.keep) f.value.entries().push_back({text, loc, Value()});
        if (f.top) {
            f.key = text;
            sawSamples_ = sawSamples_ || text == "samples";
        }
    }

    void badKey(const SourceLoc& loc) {
        Frame& f = stack_.back();
        f.haveKey = true; // the error is about this map's key: reported unless the map itself is quiet
        f.dropValue = false;
        error(loc, "a map key must be a plain text, not a list or a map");
        f.dropValue = true;
    }

    // `streamed`: a samples list whose items went to the compiler as they were read.
    void deliver(Value v, YAML::anchor_t anchor, bool streamed = false) {
        remember(anchor, v);
        if (stack_.empty()) {
            if (v.isScalar())
                diags_.error(v.loc, "an input file is a list of samples, or a map with a `samples:` list");
            return;
        }
        Frame& f = stack_.back();
        if (f.value.isList()) {
            if (f.samples) out_.add(v);
            if (f.keep) f.value.push(std::move(v));
            return;
        }
        if (!f.haveKey) { // a key that is null, or an anchored scalar
            if (v.isScalar())
                key(v.text(), v.loc);
            else
                badKey(v.loc);
            return;
        }
        if (!f.dropValue) {
            if (samplesKey(f)) {
                if (!v.isList())
                    out_.addList(v); // null: no samples; anything else: an error
                else if (!streamed)  // an alias of a list
                    for (const Value& s : v.items()) out_.add(s);
            }
            if (f.keep) f.value.entries().back().value = std::move(v);
        }
        f.haveKey = false;
        f.dropValue = false;
    }

    const std::string* file_;
    SampleCompiler& out_;
    std::size_t aliasValues_ = 0; // copied in by aliases so far
    bool aliasBudgetHit_ = false;
    bool sawSamples_ = false;
    Diagnostics diags_; // kept only if the whole file parses (a syntax error is the only message)
    std::vector<Frame> stack_;
    std::vector<Anchor> anchors_;
};

} // namespace

bool readSamplesFile(const std::string& path, SampleCompiler& out, Diagnostics& diags) {
    std::optional<std::string> text = readTextFile(path, diags);
    if (!text) return false;
    const std::string* file = internPath(path);
    try {
        TextBuf buf(*text);
        std::istream in(&buf);
        YAML::Parser parser(in);
        SampleReader reader(file, out);
        parser.HandleNextDocument(reader); // false: an empty file, which has no samples
        diags.append(reader.diags());
        return true;
    } catch (const YAML::Exception& e) {
        diags.error(locOf(e.mark, file), "YAML syntax error: " + e.msg);
    }
    return false;
}

SampleRows compileSamplesFile(const std::string& path, Program& program, Diagnostics& diags,
                              SampleCompiler::SlotFor slotFor) {
    Diagnostics values; // after what reading the file reports, as when the file was read whole first
    SampleCompiler c(program, values, std::move(slotFor));
    const bool read = readSamplesFile(path, c, diags);
    SampleRows rows = c.finish();
    if (read) diags.append(values);
    return rows;
}

} // namespace tp
