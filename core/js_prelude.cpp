#include "js_prelude.h"

#include <array>
#include <cctype>

namespace tp {

namespace {

// ROS 1 default values: numbers 0, strings '', times {secs, nsecs}, nested messages built the same way.
constexpr const char* kRosShapes = R"JS(
(function () {
  function time() { return {secs: 0, nsecs: 0}; }
  function header() { return {seq: 0, stamp: time(), frame_id: ''}; }
  function point() { return {x: 0, y: 0, z: 0}; }
  function quaternion() { return {x: 0, y: 0, z: 0, w: 0}; }
  function pose() { return {position: point(), orientation: quaternion()}; }
  function poseStamped() { return {header: header(), pose: pose()}; }
  function goalId() { return {stamp: time(), id: ''}; }
  function goalStatus() { return {goal_id: goalId(), status: 0, text: ''}; }
  var shapes = {
    std_msgs: {
      Bool: function () { return {data: false}; },
      Int32: function () { return {data: 0}; },
      Int64: function () { return {data: 0}; },
      Float32: function () { return {data: 0}; },
      Float64: function () { return {data: 0}; },
      String: function () { return {data: ''}; },
      Header: header,
      Empty: function () { return {}; }
    },
    geometry_msgs: {
      Point: point,
      Quaternion: quaternion,
      Pose: pose,
      PoseStamped: poseStamped,
      Twist: function () { return {linear: point(), angular: point()}; },
      Vector3: point
    },
    actionlib_msgs: {GoalID: goalId, GoalStatus: goalStatus},
    move_base_msgs: {
      MoveBaseGoal: function () { return {target_pose: poseStamped()}; },
      MoveBaseActionGoal: function () {
        return {header: header(), goal_id: goalId(), goal: {target_pose: poseStamped()}};
      },
      MoveBaseActionFeedback: function () {
        return {header: header(), status: goalStatus(), feedback: {base_position: poseStamped()}};
      },
      MoveBaseActionResult: function () { return {header: header(), status: goalStatus(), result: {}}; }
    },
    rosgraph_msgs: {Clock: function () { return {clock: time()}; }}
  };
  var empty = function () { return {}; };
  // A package or message no script defined: an empty object (the build warned about it by name).
  function lenient(target) {
    return new Proxy(target, {get: function (t, k) { return k in t ? t[k] : empty; }});
  }
  var ros = (typeof ROS === 'object' && ROS !== null) ? ROS : {};
  for (var pkg in shapes) {
    if (typeof ros[pkg] !== 'object' || ros[pkg] === null) ros[pkg] = {};
    for (var msg in shapes[pkg]) if (typeof ros[pkg][msg] !== 'function') ros[pkg][msg] = shapes[pkg][msg];
  }
  for (var p in ros) if (typeof ros[p] === 'object' && ros[p] !== null) ros[p] = lenient(ros[p]);
  ROS = new Proxy(ros, {get: function (t, k) { return k in t ? t[k] : lenient({}); }});
})();
)JS";

struct Known {
    std::string_view package, message;
};
constexpr std::array<Known, 21> kKnown = {{
    {"std_msgs", "Bool"},
    {"std_msgs", "Int32"},
    {"std_msgs", "Int64"},
    {"std_msgs", "Float32"},
    {"std_msgs", "Float64"},
    {"std_msgs", "String"},
    {"std_msgs", "Header"},
    {"std_msgs", "Empty"},
    {"geometry_msgs", "Point"},
    {"geometry_msgs", "Quaternion"},
    {"geometry_msgs", "Pose"},
    {"geometry_msgs", "PoseStamped"},
    {"geometry_msgs", "Twist"},
    {"geometry_msgs", "Vector3"},
    {"actionlib_msgs", "GoalID"},
    {"actionlib_msgs", "GoalStatus"},
    {"move_base_msgs", "MoveBaseGoal"},
    {"move_base_msgs", "MoveBaseActionGoal"},
    {"move_base_msgs", "MoveBaseActionFeedback"},
    {"move_base_msgs", "MoveBaseActionResult"},
    {"rosgraph_msgs", "Clock"},
}};

bool identChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

} // namespace

const std::string& jsConstantsPrelude() {
    static const std::string s = "var RUNNING = 0, SUCCESS = 1, FAILURE = 2, UNDEFINED = 3;\n";
    return s;
}

const std::string& jsRosPrelude() {
    static const std::string s = kRosShapes;
    return s;
}

std::vector<RosReference> unknownRosMessages(std::string_view text) {
    std::vector<RosReference> out;
    for (std::size_t at = text.find("ROS."); at != std::string_view::npos; at = text.find("ROS.", at + 4)) {
        if (at > 0 && (identChar(text[at - 1]) || text[at - 1] == '.')) continue;
        std::size_t p = at + 4, q = p;
        while (q < text.size() && identChar(text[q])) ++q;
        if (q >= text.size() || text[q] != '.') continue;
        std::size_t m = q + 1, e = m;
        while (e < text.size() && identChar(text[e])) ++e;
        if (e == m) continue;
        std::string_view pkg = text.substr(p, q - p), msg = text.substr(m, e - m);
        bool known = false;
        for (const Known& k : kKnown) known |= k.package == pkg && k.message == msg;
        if (known) continue;
        std::string name = std::string(pkg) + "/" + std::string(msg);
        bool seen = false;
        for (const auto& r : out) seen |= r.message == name;
        if (!seen) out.push_back({name, static_cast<int>(at)});
    }
    return out;
}

} // namespace tp
