#include "expansion_cache.h"

#include <iterator>

namespace tp {

const InstanceExpansion* ExpansionCache::find(const std::string& name, const Value& templateBody,
                                              const Value& fields) {
    const auto it = entries_.find(name);
    if (it == entries_.end() || !it->second.templateBody.sharesItemsWith(templateBody) ||
        !it->second.fields.sharesItemsWith(fields))
        return nullptr;
    it->second.used = true;
    ++hits_;
    return &it->second.expansion;
}

void ExpansionCache::store(const std::string& name, const Value& templateBody, const Value& fields,
                           const InstanceExpansion& expansion) {
    // Values that are not shared (a lent one is copied, a scalar has no items) could never be found again.
    Entry e{templateBody, fields, expansion, true};
    if (!e.templateBody.sharesItemsWith(templateBody) || !e.fields.sharesItemsWith(fields)) return;
    entries_.insert_or_assign(name, std::move(e));
}

void ExpansionCache::endBuild() {
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (!it->second.used) {
            it = entries_.erase(it);
        } else {
            it->second.used = false;
            ++it;
        }
    }
}

} // namespace tp
