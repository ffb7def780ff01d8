// Progress and cancellation of a build that runs off the UI thread (opening a big file): the reader says
// how far into the text it is, and the reader and the expander stop soon after Cancel.
#pragma once

#include <atomic>
#include <cstdint>

namespace tp {

struct BuildProgress {
    std::atomic<bool> cancel{false};
    std::atomic<std::uint64_t> bytesRead{0}; // of the document's text, as far as the reader is
    std::atomic<std::uint64_t> totalBytes{0};
    bool cancelled() const { return cancel.load(std::memory_order_relaxed); }
};

// What a cancelled build reports (its one error), so that callers can tell it from a broken file.
inline constexpr const char* kBuildCancelled = "cancelled before it was read to the end";

// The progress of the build running on this thread, or nullptr. Set for the length of a build by
// ProgressScope, so that the reader and expander need no extra parameter on every path to them.
BuildProgress* currentProgress();

class ProgressScope {
  public:
    explicit ProgressScope(BuildProgress* p);
    ~ProgressScope();
    ProgressScope(const ProgressScope&) = delete;
    ProgressScope& operator=(const ProgressScope&) = delete;

  private:
    BuildProgress* previous_;
};

} // namespace tp
