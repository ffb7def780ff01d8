// Compiles input samples into a Program's compact sample rows (sample_rows.h), one sample at a time: the
// document's `samples:` list item by item, and a samples file as it is read (samples_reader.h), so that
// both give the same values and the same messages.
#pragma once

#include "diagnostics.h"
#include "sample_rows.h"
#include "value.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace tp {

struct Program;

class SampleCompiler {
  public:
    // The slot of a sample's variable `key` (written at `keyLoc`): the caller decides whether a new slot is
    // made for it, with which scope, and whether that is worth a warning.
    using SlotFor = std::function<std::int32_t(const std::string& key, const SourceLoc& keyLoc)>;
    // A file of a million bad values would otherwise be a million messages, a hundred bytes each.
    static constexpr std::size_t kMaxListedErrors = 1000;

    // Values that are not numbers (on the numeric memory, and node states) are errors in `diags`. The
    // program's JavaScript value texts are replaced by those of the samples added here.
    SampleCompiler(Program& program, Diagnostics& diags, SlotFor slotFor);

    // One tick's sample: a {variable: value} map; null is a tick that sets nothing.
    void add(const Value& sample);
    // Each item of a `samples:` list; null is no samples, anything else an error.
    void addList(const Value& samples);
    // The numeric rows; on the JavaScript memory the variables' value texts go to program.js.samples.
    SampleRows finish();

  private:
    void error(const SourceLoc& loc, std::string message);

    Program& program_;
    Diagnostics& diags_;
    SlotFor slotFor_;
    bool js_ = false;
    SampleRows rows_;
    SampleTextRows texts_;
    std::size_t errors_ = 0; // listed or not
    SourceLoc firstUnlisted_;
};

} // namespace tp
