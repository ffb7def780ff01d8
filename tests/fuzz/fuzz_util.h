// What the libFuzzer targets share: the input as text, a scratch folder of the process's own, a run of a
// few ticks, and failing loudly (abort, so that libFuzzer saves the input as a crash).
#pragma once

#include "executor.h"
#include "input_limits.h"
#include "program.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "\n==== fuzz check failed: %s\n%s\n====\n", what, detail.c_str());
    std::fflush(stderr);
    std::abort();
}

// A folder only this process writes in (made on first use, removed at a normal exit).
inline const std::filesystem::path& scratchDir() {
    struct Dir {
        std::filesystem::path path;
        Dir() {
            std::error_code ec;
            std::string pattern =
                (std::filesystem::temp_directory_path(ec) / "treeplate-fuzz-XXXXXX").string();
            if (!mkdtemp(pattern.data())) fail("cannot make a scratch folder", pattern);
            path = pattern;
        }
        ~Dir() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static const Dir dir;
    return dir.path;
}

// Writes `content` to `name` in the scratch folder and returns its path.
inline std::string scratchFile(const char* name, std::string_view content) {
    const std::string path = (scratchDir() / name).string();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) fail("cannot write a scratch file", path);
    if (!content.empty() && std::fwrite(content.data(), 1, content.size(), f) != content.size())
        fail("cannot write a scratch file", path);
    std::fclose(f);
    return path;
}

// The input limits at about a hundredth of the defaults: the limit paths run at a hundredth of the cost,
// so that libFuzzer's -timeout and -rss_limit_mb catch work that grows faster than the input, not a
// million alias copies taking seconds under ASan and coverage. The targets that read YAML call it from
// LLVMFuzzerInitialize.
inline void useSmallLimits() {
    tp::InputLimits& l = tp::inputLimits();
    l.maxFileBytes = 1u << 20;
    l.maxAliasNodes = 10'000;
    l.maxNodes = 10'000;
    l.maxExpansionBytes = 1u << 20;
}

// Ticks a runnable program up to `ticks` times. A JavaScript call stopped by its time limit (1 s) would
// stop every later tick too: one is enough to have run that path, and 20 would pass libFuzzer's timeout.
inline void runTicks(const tp::Program& program, int ticks) {
    if (!program.runnable()) return;
    tp::Executor ex(program);
    for (int k = 0; k < ticks; ++k) {
        ex.tick();
        if (!ex.errors().empty() && ex.errors().back().message.rfind("stopped after", 0) == 0) return;
    }
}

} // namespace fuzz
