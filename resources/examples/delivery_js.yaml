# A delivery robot on JavaScript memory, in ABTM-2's style
#
# Variables are JavaScript values (numbers, strings, arrays, objects, ROS messages), conditions are
# JavaScript expressions, actions JavaScript statements (`memory: javascript`, ABTM-2's Duktape memory).
# `reach` is a template with an optional argument and a `view:` (what its hidden node shows);
# `deliver` is a Sequence* and `report` a Latch from the built-in library.
#
# Try:
# - Step (F10) and watch `pose` and `goal` in the Memory panel (expand them: pose > position > x).
#   At tick 2 a pedestrian is in the way (the samples set `pedestrian`): the robot waits, `pose` does not
#   change. `to_shelf` is SUCCESS at tick 3, `to_desk` (half speed) at tick 6, and at tick 7 `mission` is
#   SUCCESS with mode "delivered" and a line in `log`.
# - Step Back (Shift+F10) gives the objects back as they were.
# - Double-click the value of `pedestrian` in the Memory panel and type true: the robot waits at the next
#   tick.
# From the command line: treeplate-cli run delivery_js.yaml --ticks 12
memory: javascript

vars:
  pose: ROS.geometry_msgs.Pose()   # a ROS message: {position: {x, y, z}, orientation: {x, y, z, w}}
  goal: ROS.geometry_msgs.Point()
  waypoints: "[{x: 2, y: 0}, {x: 2, y: 2}, {x: 0, y: 2}]"
  mode: "'idle'"
  log: "[]"
  battery: 100
  pedestrian: false

templates:
  # Drives toward waypoint $index, at most $speed a tick; S once there.
  reach:
    args:
      required: [index]
      optional: {speed: 1}
    nodes:
      $name:
        type: sequence
        children: [~aim, ~clear, ~step, ~arrived]
        view: {waypoint: $index, speed: $speed}
      ~aim:
        type: action
        expr: "goal.x = waypoints[$index].x; goal.y = waypoints[$index].y; mode = 'moving';"
      ~clear:
        type: condition
        expr: "!pedestrian"
        true_state: S
        false_state: R
      ~step:
        type: action
        expr: |
          var dx = goal.x - pose.position.x, dy = goal.y - pose.position.y;
          var d = Math.sqrt(dx * dx + dy * dy), s = Math.min($speed, d);
          if (d > 0) { pose.position.x += dx / d * s; pose.position.y += dy / d * s; }
          battery -= 5;
      ~arrived:
        type: condition
        expr: "Math.abs(pose.position.x - goal.x) < 1e-9 && Math.abs(pose.position.y - goal.y) < 1e-9"
        true_state: S
        false_state: R
    children: []

nodes:
  mission:
    type: sequence
    children: [power, deliver, report]
  power:
    type: selector
    children: [battery_ok, go_charge]
  battery_ok: {type: condition, expr: battery > 20, true_state: S, false_state: F}
  go_charge: {type: action, expr: "mode = 'charging'; log.push('low battery: ' + battery);"}
  deliver:
    type: t/sequence_star        # a finished leg is not driven again
    children: [to_shelf, to_desk, to_door]
  to_shelf: {type: t/reach, index: 0}
  to_desk: {type: t/reach, index: 1, speed: 0.5}
  to_door: {type: t/reach, index: 2}
  report: {type: t/latch, child: done}   # done runs once: the latch keeps its S
  done: {type: action, expr: "mode = 'delivered'; log.push('delivered at battery ' + battery);"}

samples:
  - {pedestrian: false}
  - {pedestrian: true}
  - {pedestrian: false}
  - {pedestrian: false}
  - {pedestrian: false}
  - {pedestrian: false}
  - {pedestrian: false}
  - {pedestrian: false}
  - {pedestrian: false}
  - {pedestrian: false}
