// Text substitution inside a template (SPEC §6.1): `~x` -> `_<instance>_x`, `$name`, `$arg` (longest
// argument name first), a scalar that is exactly `$listarg` -> the list (spliced into lists), keys too.
#pragma once

#include "diagnostics.h"
#include "value.h"

#include <string>
#include <utility>
#include <vector>

namespace tp {

class Substitution {
  public:
    explicit Substitution(std::string instanceName);
    // Adds or replaces an argument (scalar or list of scalars).
    void set(const std::string& name, Value value);
    const Value* get(const std::string& name) const;

    std::string text(const std::string& s, const SourceLoc& loc, Diagnostics& diags) const;
    // The substituted value. A scalar whose text changed gets a position map (Value::locate): its
    // characters point where they are written in `v`; those of an argument's text, at its `$arg`.
    Value value(const Value& v, Diagnostics& diags) const;

  private:
    const Value* wholeList(const Value& v) const; // the list argument a scalar names exactly, if any
    // text(); with `src`, also fills `map` with where each output character comes from in `src`.
    // Returns false if nothing was substituted (`out` is then not written).
    bool apply(const std::string& s, const SourceLoc& loc, Diagnostics& diags, std::string& out,
               const Value* src, TextMapBuilder* map) const;
    std::string instance_;
    std::string prefix_;                              // what `~` becomes: `_<instance>_`
    std::vector<std::pair<std::string, Value>> args_; // longest name first
};

} // namespace tp
