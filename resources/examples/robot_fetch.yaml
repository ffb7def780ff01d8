# A fetch robot in ABTM-1's style, with templates and input samples
#
# The robot waits for `start`, drives to the shelf, grips the object, brings it home and lets it go.
# Written as ABTM-1 files are: `common.root_child` names the root, `variables` lists the inputs and
# outputs, `set` gives constants, conditions use S/F/R. `go_to` and `grip` are templates of this file;
# `mission` is a Sequence* from the built-in library, so a step that has finished is not run again.
#
# Try:
# - File > Open Input Samples: robot_fetch_input.yaml (the ticks' inputs; from the command line:
#   treeplate-cli run robot_fetch.yaml --samples robot_fetch_input.yaml --states).
# - Step (F10) seven times: `main` is RUNNING at ticks 1 to 6 and SUCCESS at tick 7, where `delivered`
#   becomes 1. At tick 1 `on_start` is RUNNING (start = 0); from tick 2 `cmd_move` is SHELF (1).
# - At tick 4 `to_shelf` turns SUCCESS (at_shelf = 1) and `pick` starts (cmd_grip = 1). At tick 5 the
#   input at_shelf is 0 again, yet `to_shelf` stays SUCCESS: its latch in `mission` no longer ticks it
#   (it is drawn dimmed). Double-click `mission` (or press E) to see the latches.
# - Double-click `to_shelf` to expand the templated node: `_to_shelf_send` and `_to_shelf_there`.
common:
  root_child: main

variables:
  input: [start, at_shelf, gripper_closed, holding, at_home]
  output_no_send_zero: [cmd_move, cmd_grip, delivered]

set:
  SHELF: 1
  HOME: 2

templates:
  # Drives to $place: sends `cmd_move` every tick, RUNNING until the input $arrived is 1.
  go_to:
    args:
      required: [place, arrived]
    nodes:
      $name:
        type: sequence
        children: [~send, ~there]
      ~send:
        type: action
        assign:
          cmd_move: $place
      ~there:
        type: condition
        S: $arrived = 1
        R: default
    children: []

  # Closes the gripper; SUCCESS once the object is held, FAILURE if the gripper closed on nothing.
  grip:
    args:
      required: [held]
      optional:
        closed: gripper_closed
    nodes:
      $name:
        type: sequence
        children: [~close, ~check]
      ~close:
        type: action
        assign:
          cmd_grip: 1
      ~check:
        type: condition
        S: $held = 1
        F: $closed = 1 & $held = 0
        R: default
    children: []

nodes:
  main:
    type: sequence
    children: [on_start, mission]

  on_start:
    type: condition
    S: start = 1
    F: start < 0
    R: default

  mission:
    type: t/sequence_star
    children: [to_shelf, pick, to_home, drop]

  to_shelf:
    type: t/go_to
    place: SHELF
    arrived: at_shelf

  pick:
    type: t/grip
    held: holding

  to_home:
    type: t/go_to
    place: HOME
    arrived: at_home

  drop:
    type: action
    assign:
      cmd_grip: 0
      delivered: 1
