#include "build_progress.h"

namespace tp {

namespace {
thread_local BuildProgress* tlsProgress = nullptr;
}

BuildProgress* currentProgress() {
    return tlsProgress;
}

ProgressScope::ProgressScope(BuildProgress* p) : previous_(tlsProgress) {
    tlsProgress = p;
}

ProgressScope::~ProgressScope() {
    tlsProgress = previous_;
}

} // namespace tp
