// Reading a Document from YAML (both ABTM dialects) and writing it back deterministically.
#pragma once

#include "diagnostics.h"
#include "document.h"

#include <optional>
#include <string>

namespace tp {

// Parses a tree or template-library file. Structural problems of sections are reported in `diags`;
// the document is returned as far as it could be read (nothing only on a YAML syntax error).
std::optional<Document> parseDocument(const std::string& text, const std::string& path, Diagnostics& diags);
std::optional<Document> loadDocumentFile(const std::string& path, Diagnostics& diags);

// The document as one YAML map, sections in the order they were read (new ones in canonical order).
Value documentToValue(const Document& doc);
// Deterministic YAML: the same document gives the same bytes; parseDocument(saveDocument(d)) == d.
std::string saveDocument(const Document& doc);

// An input-samples file: a top-level `samples:` list, or a plain list of {variable: value} maps.
std::optional<Value> loadSamplesFile(const std::string& path, Diagnostics& diags);

} // namespace tp
