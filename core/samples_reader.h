// Reads an input-samples file (a top-level `samples:` list, or a plain list of {variable: value} maps) as
// a stream of yaml-cpp events: each sample is built as a small located Value, compiled and dropped, so the
// file never exists as one located tree (which took about 75 times the file's size). It reports what
// reading the whole file with loadSamplesFile reports: a YAML syntax error (and then nothing else), duplicate
// keys, keys that are not texts, and a file of another shape.
#pragma once

#include "diagnostics.h"
#include "sample_compiler.h"

#include <string>

namespace tp {

// Adds every sample of the file at `path` to `out`. False when the file does not read (missing, too big, a
// YAML syntax error): the reason is in `diags`, and what `out` was given is to be dropped.
bool readSamplesFile(const std::string& path, SampleCompiler& out, Diagnostics& diags);

// The samples of the file at `path` compiled for `program` (SampleCompiler), as `run --samples` compiles
// them: the messages of reading the file first, then those of its values (none if it does not read).
SampleRows compileSamplesFile(const std::string& path, Program& program, Diagnostics& diags,
                              SampleCompiler::SlotFor slotFor);

} // namespace tp
