// Compiled expressions kept from one build to the next. An edit of a big tree compiles every condition and
// assignment again, yet almost every text is one the last build compiled: its lowered code is copied with
// the slots of this build bound into it instead of being parsed and lowered again (a fifth of an edit of
// 20,000 nodes). A kept text calls the resolver exactly as compiling it does (the same names at the same
// columns, in the same order), so slots are made in the same order and every "declared nowhere" message
// comes back; its own warnings come back with it.
#pragma once

#include "expression.h"

#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace tp {

class ExpressionCache {
  public:
    // compileExpression(text, resolve), from the last build's copy of the text when there is one. A text that
    // did not compile is not kept.
    ExprResult compile(std::string_view text, const SlotResolver& resolve);
    // Ends a build: the texts it did not compile are forgotten.
    void endBuild();
    std::size_t size() const { return entries_.size(); }
    std::size_t hits() const { return hits_; }
    // A build holds this while it compiles; a second build at the same time goes without the cache.
    std::mutex& inUse() { return inUse_; }

  private:
    struct Read {
        std::int32_t name = 0; // index into Entry::names
        int column = 1;
    };
    struct Entry {
        std::vector<FastInstr> code; // slots are indices into names
        int maxStack = 0;
        std::vector<std::string> names; // each name read, once
        std::vector<Read> reads;        // every identifier, in the order the resolver was called
        std::vector<ExprDiag> diags;
        bool used = true;
    };
    struct Hash {
        using is_transparent = void;
        std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    std::unordered_map<std::string, Entry, Hash, std::equal_to<>> entries_;
    std::size_t hits_ = 0;
    std::mutex inUse_;
};

} // namespace tp
