// Writes a Value as YAML, byte for byte the same for the same Value, so that saved behaviour-tree files
// diff cleanly. Block maps in entry order, short scalar lists in flow style, plain scalars wherever a YAML
// 1.2 parser (yaml-cpp) reads them back as the same text, double quotes otherwise.
#pragma once

#include "value.h"

#include <string>
#include <string_view>

namespace tp {

struct EmitOptions {
    // Spaces per nesting level; values below 2 are treated as 2, since a list dash needs "- ".
    int indent = 2;
    // A scalar list is written `[a, b]` when its whole line, indentation and key included, fits in this
    // many columns (characters, not bytes).
    int flowListWidth = 100;
};

// The document, ending with exactly one "\n". Top-level map entries are separated by one blank line.
std::string emitYaml(const Value& root, const EmitOptions& opt = {});

// One scalar as it would be written in block context: plain if safe, else double-quoted with escapes.
std::string emitScalar(const std::string& text);

// The value on one line in flow style (`{type: x, children: [a, b]}`, `~`, a scalar quoted where a flow
// collection needs it): what a patch writes among flow-style neighbours.
std::string emitFlow(const Value& v);

// The value as block lines whose first key or dash is at column `col`, each line ending with "\n" (a
// scalar or an empty collection: its one-line form). What a patch inserts among block-style neighbours.
std::string emitBlock(const Value& v, int col, const EmitOptions& opt = {});

// One map entry, `key: value` and the value's lines, with its key at column `col`: the lines emitYaml
// writes for that entry of a map at that column. A writer that streams a document writes it piece by piece.
std::string emitEntry(std::string_view key, const Value& value, int col, const EmitOptions& opt = {});

} // namespace tp
