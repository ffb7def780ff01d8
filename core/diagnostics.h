// Errors and warnings with their source location, formatted as `file:line:col: severity: message`.
#pragma once

#include "source_loc.h"

#include <string>
#include <vector>

namespace tp {

enum class Severity { Error, Warning };

struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLoc loc;
    std::string message;

    std::string format() const;
};

class Diagnostics {
  public:
    void error(const SourceLoc& loc, std::string message);
    void warning(const SourceLoc& loc, std::string message);
    void add(Diagnostic d);
    void append(const Diagnostics& other);

    bool hasErrors() const { return errorCount_ > 0; }
    int errorCount() const { return errorCount_; }
    const std::vector<Diagnostic>& all() const { return items_; }
    bool empty() const { return items_.empty(); }
    // All diagnostics, one formatted line each.
    std::string formatAll() const;

  private:
    std::vector<Diagnostic> items_;
    int errorCount_ = 0;
};

} // namespace tp
