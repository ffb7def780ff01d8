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
    Value value(const Value& v, Diagnostics& diags) const;

  private:
    const Value* wholeList(const Value& v) const; // the list argument a scalar names exactly, if any
    std::string instance_;
    std::vector<std::pair<std::string, Value>> args_; // longest name first
};

} // namespace tp
