#include "diagnostics.h"

#include <mutex>
#include <set>

namespace tp {

const std::string* internPath(std::string_view path) {
    static std::mutex mutex;
    static std::set<std::string, std::less<>> paths;
    std::lock_guard lock(mutex);
    auto it = paths.find(path);
    if (it == paths.end()) it = paths.emplace(path).first;
    return &*it;
}

std::string Diagnostic::format() const {
    std::string out = loc.file && !loc.file->empty() ? *loc.file : std::string("<input>");
    if (loc.line > 0) {
        out += ':' + std::to_string(loc.line);
        if (loc.column > 0) out += ':' + std::to_string(loc.column);
    }
    out += severity == Severity::Error ? ": error: " : ": warning: ";
    out += message;
    return out;
}

void Diagnostics::error(const SourceLoc& loc, std::string message) {
    items_.push_back({Severity::Error, loc, std::move(message)});
    ++errorCount_;
}

void Diagnostics::warning(const SourceLoc& loc, std::string message) {
    items_.push_back({Severity::Warning, loc, std::move(message)});
}

void Diagnostics::add(Diagnostic d) {
    if (d.severity == Severity::Error) ++errorCount_;
    items_.push_back(std::move(d));
}

void Diagnostics::append(const Diagnostics& other) {
    for (const auto& d : other.items_) items_.push_back(d);
    errorCount_ += other.errorCount_;
}

std::string Diagnostics::formatAll() const {
    std::string out;
    for (const auto& d : items_) out += d.format() + '\n';
    return out;
}

} // namespace tp
