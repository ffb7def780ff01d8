// What every JavaScript memory starts with before the document's scripts and variables: the four state
// constants (SPEC §1) and built-in shapes of the common ROS 1 messages, so that ABTM-2 files that construct
// `ROS.std_msgs.Float32()` run without ABTM-2's generated message scripts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tp {

// Global code run first: SUCCESS, FAILURE, RUNNING, UNDEFINED.
const std::string& jsConstantsPrelude();
// Global code run after the document's scripts: defines each built-in ROS message that no script defined
// (ROS.<package>.<Message>() returns a fresh object with ROS's default field values); any other message
// name constructs an empty object.
const std::string& jsRosPrelude();

// The ROS messages `text` constructs (`ROS.pkg.Msg(`) that have no built-in shape, as `pkg/Msg`, with the
// offset of each; in order, once each.
struct RosReference {
    std::string message;
    int offset = 0;
};
std::vector<RosReference> unknownRosMessages(std::string_view text);

} // namespace tp
