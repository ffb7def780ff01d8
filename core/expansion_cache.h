// Template expansions kept from one build to the next. An edit of a big tree expands every templated node
// again, yet almost all of them are the same instance of the same template with the same fields: their
// substituted node collections are taken from the last build instead of substituted again (a third of an
// edit of 20,000 expanded nodes).
#pragma once

#include "expander.h"

#include <mutex>
#include <string>
#include <unordered_map>

namespace tp {

class ExpansionCache {
  public:
    // What the last build (or this one) generated for instance `name` from these very values: the template's
    // body and the instance's fields must share their items with the ones it was made from (copies that
    // neither changed since: equal, locations and all). Null when there is none.
    const InstanceExpansion* find(const std::string& name, const Value& templateBody, const Value& fields);
    // Keeps an expansion that succeeded without a message (a hit reports nothing).
    void store(const std::string& name, const Value& templateBody, const Value& fields,
               const InstanceExpansion& expansion);
    // Ends a build: what it did not use is forgotten.
    void endBuild();
    std::size_t size() const { return entries_.size(); }
    std::size_t hits() const { return hits_; }
    // A build holds this while it expands; a second build at the same time goes without the cache.
    std::mutex& inUse() { return inUse_; }

  private:
    struct Entry {
        Value templateBody, fields; // held, so that their items are not freed and reused by other values
        InstanceExpansion expansion;
        bool used = true;
    };
    std::unordered_map<std::string, Entry> entries_;
    std::size_t hits_ = 0;
    std::mutex inUse_;
};

} // namespace tp
