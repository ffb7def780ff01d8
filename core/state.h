// The four node states and their text forms (SPEC §1).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace tp {

enum class State : std::uint8_t { Running = 0, Success = 1, Failure = 2, Undefined = 3 };

// Accepts S/SUCCESS, F/FAILURE/FAILED, R/RUNNING, U/UNDEFINED/NONE, case-insensitive.
std::optional<State> parseState(std::string_view text);
// "RUNNING", "SUCCESS", "FAILURE", "UNDEFINED".
std::string_view stateName(State s);
// "R", "S", "F", "U".
char stateLetter(State s);
// A memory value read as a state: 0..3 exactly, anything else is UNDEFINED.
inline State stateFromValue(double v) {
    if (v == 0.0) return State::Running;
    if (v == 1.0) return State::Success;
    if (v == 2.0) return State::Failure;
    return State::Undefined;
}

} // namespace tp
