// Which memory a document runs on (SPEC §9) and why: ABTM-1's numbers, or ABTM-2's JavaScript globals.
// First match wins: the command line's --memory; the document's own `memory:` key; `import.memory` in
// the document or a file it imports; an expression only JavaScript reads; else numeric.
#pragma once

#include "document.h"
#include "source_loc.h"
#include "tree.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tp {

enum class MemoryKind : std::uint8_t { Numeric, JavaScript };

struct MemoryChoice {
    MemoryKind kind = MemoryKind::Numeric;
    std::string reason; // "`import.memory`", "`'` in an expression", ... (see describeMemory)
    SourceLoc loc;      // where the reason is written, when it is
};

// "javascript" (or "js") and "numeric"; nullopt for anything else.
std::optional<MemoryKind> parseMemoryKind(std::string_view text);
const char* memoryKindName(MemoryKind k); // "JavaScript" / "numeric"

// `memoryImport`: where the document or an import has `import.memory` (!known() if nowhere).
MemoryChoice chooseMemory(const Document& doc, const SourceLoc& memoryImport, const Tree& tree,
                          std::optional<MemoryKind> forced);

// Whether `loc` is inside the built-in template library (written for the numeric grammar, run on both).
bool fromBuiltinTemplate(const SourceLoc& loc);

// One line for validate and the Errors panel: "runs on JavaScript memory: `import.memory` (file:2:3)".
std::string describeMemory(const MemoryChoice& c);

} // namespace tp
