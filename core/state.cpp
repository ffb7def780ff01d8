#include "state.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace tp {

std::optional<State> parseState(std::string_view text) {
    std::string up(text);
    std::transform(up.begin(), up.end(), up.begin(), [](unsigned char c) { return std::toupper(c); });
    if (up == "S" || up == "SUCCESS") return State::Success;
    if (up == "F" || up == "FAILURE" || up == "FAILED") return State::Failure;
    if (up == "R" || up == "RUNNING") return State::Running;
    if (up == "U" || up == "UNDEFINED" || up == "NONE") return State::Undefined;
    return std::nullopt;
}

std::string_view stateName(State s) {
    switch (s) {
    case State::Running:
        return "RUNNING";
    case State::Success:
        return "SUCCESS";
    case State::Failure:
        return "FAILURE";
    case State::Undefined:
        break;
    }
    return "UNDEFINED";
}

char stateLetter(State s) {
    return "RSFU"[static_cast<int>(s)];
}

} // namespace tp
